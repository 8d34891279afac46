"""Named random streams for common random numbers.

Every draw comes from a Generator seeded by SeedSequence(seed, purpose, *keys),
never from global state, so all methods run with one seed share the launch,
the measurement noise of each (robot, k-th measurement) and the comms draw of
each (step, sender, receiver), and the pilot survey of a calibration seed.
The statistics draw their seed resamples and sign flips from streams too, and the
random control (msgutil.sim.controls) its send decisions from "random_control", and
distance-only at its atom from "atom_control".
"""

from __future__ import annotations

import numpy as np

PURPOSES = {"launch": 0, "noise": 1, "comms": 2, "ties": 3, "pilot": 4, "bootstrap": 5, "sign_flip": 6, "random_control": 7,
            "atom_control": 8}


def stream(seed: int, purpose: str, *keys: int) -> np.random.Generator:
    """A Generator for (seed, purpose, keys...); the same arguments give the same draws."""
    return np.random.default_rng(np.random.SeedSequence([int(seed), PURPOSES[purpose], *map(int, keys)]))
