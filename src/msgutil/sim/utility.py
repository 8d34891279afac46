"""Message utilities (eq. 7-11), the expected utility (eq. 12, with p_est of eq. 13) and the decision.

A utility takes the context of the sending robot i at one step and returns
u^j for one teammate j. Config names map to implementations through
``get_utility``; Always and Never are the constant baselines.
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass, field

import numpy as np

from msgutil.sim import controls
from msgutil.sim.gp import LatticeGP, NumericalError
from msgutil.sim.objective import Objective
from msgutil.sim.planner import Grid, best_moves


@dataclass
class Message:
    """M_t^i = (i, g^i_t, X^i_t, Y^i_t): sender, its cell, lattice points (rows, cols) and values y (k*k,)."""

    sender: int
    cell: tuple[int, int]
    rows: np.ndarray
    cols: np.ndarray
    y: np.ndarray
    step: int = 0  # the global step t at which it was measured
    _added: weakref.WeakKeyDictionary = field(default_factory=weakref.WeakKeyDictionary, repr=False)

    def added_to(self, model: LatticeGP) -> LatticeGP:
        """model conditioned on this message too (memoised per model)."""
        if model not in self._added:
            self._added[model] = model.extend(self.rows, self.cols, self.y)
        return self._added[model]

    def built_on(self, model: LatticeGP) -> LatticeGP | None:
        """``added_to(model)`` if somebody already built it, else None."""
        return self._added.get(model)


class Knowledge:
    """A GP model and the messages conditioned on since it was last read.

    ``receive`` only files a message; reading ``model`` conditions on everything
    filed, in arrival order, in one ``extend_parts`` block. A belief that the
    method never reads (Always, Never, Ego-reward) therefore costs nothing, and a
    robot takes the messages of a round in one block. A message whose "model plus
    message" a utility already built for the current model is taken over instead
    of filed.
    """

    def __init__(self, model: LatticeGP):
        self._model = model
        self._filed: list[Message] = []

    def receive(self, msg: Message) -> None:
        """Condition on msg from now on."""
        built = None if self._filed else msg.built_on(self._model)
        if built is None:
            self._filed.append(msg)
        else:
            self._model = built

    @property
    def model(self) -> LatticeGP:
        """The GP conditioned on every message received so far."""
        if self._filed:
            self._model = self._model.extend_parts([(m.rows, m.cols, m.y) for m in self._filed])
            self._filed = []
        return self._model


class Teammate(Knowledge):
    """What robot i believes of teammate j: last known cell g^j and the GP over M^j."""

    def __init__(self, cell: tuple[int, int], model: LatticeGP):
        super().__init__(model)
        self.cell = cell
        self._greedy = None  # (ctx, model, cell, best moves) of the last ``greedy_moves``

    def greedy_moves(self, ctx: Context) -> list[tuple[int, int]]:
        """``best_moves`` of the believed model from the believed cell, reused while neither changes."""
        model = self.model
        memo = self._greedy
        if memo is None or memo[0] is not ctx or memo[1] is not model or memo[2] != self.cell:
            memo = self._greedy = (ctx, model, self.cell, best_moves(model, self.cell, ctx.grid, ctx.objective, ctx.tie_rtol))
        return memo[3]


@dataclass(frozen=True)
class Context:
    """What every utility may use: geometry, the objective, the planner's tie tolerance, the
    cell's seed (for a method's own ``msgutil.sim.streams`` stream) and the team size N
    (mission.n_robots; None in a context made outside a mission)."""

    grid: Grid
    objective: Objective
    tie_rtol: float
    seed: int = 0
    n_robots: int | None = None


def reward(ctx: Context, msg: Message, own_before: LatticeGP, mate: Teammate) -> float:
    """eq. 7: the reward i believes j would get, f(X; Y, GP^j); inf if j holds no data."""
    if mate.model.n == 0:
        return math.inf
    return ctx.objective.value(mate.model, msg.added_to(mate.model), msg.rows, msg.cols)


def action(ctx: Context, msg: Message, own_before: LatticeGP, mate: Teammate) -> float:
    """eq. 8: inf if j's greedy next move from g^j changes with the message, else the reward.

    The greedy choice is compared as the set of tied-best moves, so no random
    tie-break enters the sender's prediction of j.
    """
    if mate.model.n == 0:
        return math.inf
    without = mate.greedy_moves(ctx)
    with_msg = best_moves(msg.added_to(mate.model), mate.cell, ctx.grid, ctx.objective, ctx.tie_rtol)
    if without != with_msg:
        return math.inf
    return reward(ctx, msg, own_before, mate)


def ego_reward(ctx: Context, msg: Message, own_before: LatticeGP, mate: Teammate) -> float:
    """eq. 9: the reward i itself got, f(X; Y, GP^i) with GP^i before the new data."""
    return ctx.objective.value(own_before, msg.added_to(own_before), msg.rows, msg.cols)


def always(ctx: Context, msg: Message, own_before: LatticeGP, mate: Teammate) -> float:
    """eq. 10: infinite utility, every message is sent."""
    return math.inf


def never(ctx: Context, msg: Message, own_before: LatticeGP, mate: Teammate) -> float:
    """eq. 11: zero utility, no message is sent."""
    return 0.0


# What each utility reads (msgutil.sim.controls): the teammate's beliefs M^j, the quantile set.
for _fn, _beliefs, _quantiles in ((reward, True, True), (action, True, True), (ego_reward, False, True),
                                  (always, False, False), (never, False, False)):
    _fn.reads_beliefs, _fn.reads_quantiles = _beliefs, _quantiles

UTILITIES = {
    "action": action,
    "always": always,
    "ego_reward": ego_reward,
    "never": never,
    "reward": reward,
}

# Which Always-run threshold each method compares against (paper: T_rw for Reward and Action);
# a thresholds mapping that holds the method's own name (thresholds.runs: own) takes precedence.
THRESHOLD_OF = {"action": "reward", "reward": "reward", "ego_reward": "ego_reward"}
THRESHOLD_NAMES = ("reward", "ego_reward")
THRESHOLD_METHODS = tuple(sorted(THRESHOLD_OF))


def get_utility(name: str, custom: dict | None = None):
    """The method registered under a config name: a paper utility, a control (``distance``,
    ``random_p<100 p>``) or a user's method of ``custom`` ({name: 'module:attr'}), whose
    every value is checked (``controls.UserMethod``)."""
    if name in UTILITIES:
        return UTILITIES[name]
    if name in controls.CONTROLS:
        return controls.CONTROLS[name]
    if controls.family(name) == "distance":  # distance_q<pct>, distance_a<100 s>: the frontier's settings
        return controls.distance
    if controls.random_probability(name) is not None:
        return controls.random_draw
    if custom and name in custom:
        return controls.UserMethod(name, custom[name])
    valid = ", ".join([*sorted(UTILITIES), *controls.CONTROLS, "random_p<100 p>", *(custom or {})])
    raise ValueError(f"unknown utility {name!r}; valid names: {valid}")


def threshold_for(method: str, thresholds: dict, custom=()) -> float:
    """T for a method: its own thresholds[method] if given (e.g. 'action', or a control's or
    user's method), else T_rw or T_ego from thresholds {'reward', 'ego_reward'}; 0 for
    Always, inf for Never, 1 - p for random_p<100 p> (``msgutil.sim.controls``).
    ``custom``: the names of users' methods (experiment.custom_methods), each of which
    needs its own threshold."""
    if method == "always":
        return 0.0
    if method == "never":
        return math.inf
    p = controls.random_probability(method)
    if p is not None:
        return round(1.0 - p, 12)
    own = UTILITIES[method].__name__ if method in UTILITIES else method
    name = own if own in thresholds else THRESHOLD_OF.get(own, own)
    known = method in UTILITIES or controls.family(method) in controls.CONTROLS or method in custom
    if name not in thresholds and not known:
        valid = ", ".join([*sorted(UTILITIES), *controls.CONTROLS, "random_p<100 p>"])
        raise ValueError(f"unknown utility {method!r}; valid names: {valid}, or a user's method with its own threshold")
    if name not in thresholds:
        raise ValueError(f"method {method!r} needs the {name!r} threshold; none was given")
    return float(thresholds[name])


def expected_utility(utilities: np.ndarray, p_est: np.ndarray) -> float:
    """eq. 12: U = sum_j p_est(j) u^j / (N - 1) over the N - 1 teammates; inf if any u^j is inf.

    A NaN u^j raises NumericalError: it would otherwise compare false and silently not send.
    """
    utilities = np.asarray(utilities, dtype=float)
    if np.isnan(utilities).any():
        raise NumericalError(f"utility: NaN utility for teammate(s) at positions {np.flatnonzero(np.isnan(utilities)).tolist()}")
    if np.isinf(utilities).any():
        return math.inf
    return float(np.dot(p_est, utilities) / len(utilities))


def decide(expected: float, threshold: float) -> bool:
    """Send iff U >= T (an infinite U always passes; Never's T is inf and U is 0); NaN raises."""
    if math.isnan(expected) or math.isnan(threshold):
        raise NumericalError(f"decision: expected utility {expected} or threshold {threshold} is NaN")
    return math.isinf(expected) or expected >= threshold
