"""Users' methods tried once on a small synthetic step, before any job runs.

``check_methods`` calls each method of ``experiment.custom_methods`` (``controls.UserMethod``)
for two teammates of a 4 x 4 grid of 2 x 2 footprints: one the sender believes holds no
data, one it believes holds a measurement. A value that is no utility (not a number, NaN,
negative) or an exception is a ``ConfigError`` naming ``experiment.custom_methods.<name>``
and what the method returned or raised. It takes a few milliseconds; the workflow calls
it when it reads the configuration (every output root's), the Python API in
``msgutil.load_config`` and ``msgutil simulate`` after loading theirs.

A probe cannot prove a method right: one that fails only on some fields or steps still
fails at run time, where the error names the cell, step and robot (``msgutil.sim.mission``).
"""

from __future__ import annotations

import functools

from msgutil.config import ConfigError
from msgutil.data.field import synthetic
from msgutil.sim.controls import MethodError, UserMethod
from msgutil.sim.gp import Hyper, Lattice, LatticeGP
from msgutil.sim.objective import Objective
from msgutil.sim.planner import Grid
from msgutil.sim.utility import Context, Message, Teammate

PROBE_GRID, PROBE_FOOTPRINT = 4, 2
PROBE_HYPER = Hyper(length_scale_m=8.0, signal_var=0.05, mean=0.5, noise_var=0.05**2)


@functools.cache
def _scene():
    """(field, grid, objective) of the probe: a synthetic field, cached per process."""
    field = synthetic(PROBE_GRID, PROBE_FOOTPRINT, (16.0, 16.0), seed=0)
    grid = Grid(field.cell_valid, field.footprint, field.cell_centres("m"))
    return field, grid, Objective([0.1, 0.5, 0.9], field.valid_points(), 1e-6)


def probe_step():
    """(ctx, msg, own_before, mates): robot 0 measured cell (1, 1) at step 0, its own model
    holds one earlier measurement, and it believes teammate 1 holds nothing and teammate
    2 that measurement (fresh objects at each call, so one probe cannot change another)."""
    field, grid, objective = _scene()
    prior = LatticeGP(Lattice(field.x_m, field.y_m, PROBE_HYPER))
    earlier = grid.points((0, 0))
    own_before = prior.extend(*earlier, field.values[earlier])
    rows, cols = grid.points((1, 1))
    msg = Message(0, (1, 1), rows, cols, field.values[rows, cols], step=0)
    mates = [Teammate((2, 2), prior), Teammate((0, 1), own_before)]
    return Context(grid, objective, 1e-9, seed=0), msg, own_before, mates


def check_method(name: str, spec: str) -> None:
    """ConfigError naming experiment.custom_methods.<name> if the method fails the probe."""
    method = UserMethod(name, spec)
    ctx, msg, own_before, mates = probe_step()
    try:
        for mate in mates:
            method(ctx, msg, own_before, mate)
    except MethodError as err:
        where = f"config key experiment.custom_methods.{name}: tried on a small synthetic step before any job"
        raise ConfigError(f"{where}, {err}") from err.__cause__


def check_methods(*configs: dict) -> None:
    """``check_method`` for every (name, spec) of the configurations' experiment.custom_methods, once each."""
    for name, spec in dict.fromkeys(pair for cfg in configs for pair in cfg["experiment"]["custom_methods"].items()):
        check_method(name, spec)
