"""The lossy, distance-dependent broadcast network (eq. 6 and 13).

Distances, r and 1 / eta share one unit: metres, or cell widths with
network.distance_unit: cells (the mission's Grid measures in it).
"""

from __future__ import annotations

import numpy as np
from scipy.special import expit


def p_success(distance_m, eta: float, radius_m: float):
    """eq. 6: 1 / (1 + exp(eta (d - r))), elementwise."""
    return expit(-eta * (np.asarray(distance_m, dtype=float) - radius_m))


def p_estimated(believed_distance_m: float, eta: float, radius_m: float) -> float:
    """eq. 13: p_success of the believed distance within r, else the optimistic p_success(r)."""
    return float(p_success(min(believed_distance_m, radius_m), eta, radius_m))


def delivered(uniform: float, distance_m: float, eta: float, radius_m: float) -> bool:
    """Whether a broadcast with comms draw `uniform` in [0, 1) reaches a receiver at distance_m."""
    return bool(uniform < p_success(distance_m, eta, radius_m))
