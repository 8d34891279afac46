"""The names of the built-in method settings that the configuration and the simulator share:
``random_p<100 p>`` (the random control), and the frontier's ``distance_q<pct>`` and
``distance_a<100 s>`` (``msgutil.sim.controls``). No user's method may take such a name."""

from __future__ import annotations

RANDOM_PREFIX = "random_p"
DISTANCE_PERCENTILE_PREFIX = "distance_q"
DISTANCE_ATOM_PREFIX = "distance_a"
RESERVED_PREFIXES = (RANDOM_PREFIX, DISTANCE_PERCENTILE_PREFIX, DISTANCE_ATOM_PREFIX)


def distance_percentile_name(pct: float) -> str:
    """The method name of distance-only thresholded at percentile pct: distance_q42.5 for 42.5."""
    return f"{DISTANCE_PERCENTILE_PREFIX}{round(float(pct), 6):g}"


def distance_atom_name(s: float) -> str:
    """The method name of distance-only at its atom, sending there with probability s: distance_a40 for 0.4."""
    return f"{DISTANCE_ATOM_PREFIX}{round(100 * float(s), 6):g}"
