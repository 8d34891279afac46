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
    if _moves_change(ctx, msg, mate):
        return math.inf
    return reward(ctx, msg, own_before, mate)


def _moves_change(ctx: Context, msg: Message, mate: Teammate) -> bool:
    """Whether j's tied-best greedy moves from g^j differ with the message (``action``)."""
    without = mate.greedy_moves(ctx)
    with_msg = best_moves(msg.added_to(mate.model), mate.cell, ctx.grid, ctx.objective, ctx.tie_rtol)
    return without != with_msg


def ego_reward(ctx: Context, msg: Message, own_before: LatticeGP, mate: Teammate) -> float:
    """eq. 9: the reward i itself got, f(X; Y, GP^i) with GP^i before the new data."""
    return ctx.objective.value(own_before, msg.added_to(own_before), msg.rows, msg.cols)


# What a call of a utility leaves behind besides its value (``skip_effects``, run in its place
# where ``decide_lazily`` skips it): the models it builds and the L^-1 K(X, P) it memoises on
# them, which later models derive theirs from. Their last bits depend on which point sets are
# solved together, so a skipped call must build the same ones, in the same order, for every
# later value to be bit for bit the one that evaluating every utility gives. What it leaves out
# is the objective f (the posterior means, the KDE, the variance term), which memoises only
# pure functions of a model.
def _skip_reward(ctx: Context, msg: Message, own_before: LatticeGP, mate: Teammate) -> None:
    if mate.model.n:
        msg.added_to(mate.model)


def _skip_action(ctx: Context, msg: Message, own_before: LatticeGP, mate: Teammate) -> None:
    if mate.model.n:
        _moves_change(ctx, msg, mate)


def _skip_ego_reward(ctx: Context, msg: Message, own_before: LatticeGP, mate: Teammate) -> None:
    msg.added_to(own_before)


reward.skip_effects, action.skip_effects, ego_reward.skip_effects = _skip_reward, _skip_action, _skip_ego_reward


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
    So does a negative one: every utility is >= 0 (eq. 7-11; a user's method is checked,
    ``controls.check_value``), which ``decide_lazily`` relies on.
    """
    utilities = np.asarray(utilities, dtype=float)
    if np.isnan(utilities).any():
        raise NumericalError(f"utility: NaN utility for teammate(s) at positions {np.flatnonzero(np.isnan(utilities)).tolist()}")
    if (utilities < 0).any():
        raise NumericalError(f"utility: negative utility for teammate(s) at positions {np.flatnonzero(utilities < 0).tolist()}")
    if np.isinf(utilities).any():
        return math.inf
    return float(np.dot(p_est, utilities) / len(utilities))


# What a mission's outputs read of the deciding method's utilities (``decide_lazily``), from
# least to most: the decision only; whether U is infinite, and U where it is finite; every u^j.
EVALUATE = ("decision", "infinite", "all")
# U below this (and above 0) is not bounded by relative rounding errors (subnormal products).
_LAZY_TINY = 1e-290


def decide_lazily(evaluate_one, weights: np.ndarray, threshold: float, evaluate: str = "all"):
    """(u (n,), U, send): eq. 12 and the decision ``decide(U, T)`` for n >= 1 teammates, calling
    ``evaluate_one(k)`` for u^k only until what ``evaluate`` asks for is known.

    ``evaluate`` (``EVALUATE``): "all" calls it for every k, and u, U and send are those of
    ``expected_utility`` and ``decide``. "infinite" stops at the first infinite u^k (then U
    is inf and the message is sent, as any infinite u^j makes it). "decision" stops there
    too, and also as soon as the utilities so far prove U >= T: every u^j >= 0 and every
    weight >= 0, so the u^j not yet known add nothing below, and the bound ``lower`` that
    the known ones give is at most the U that ``expected_utility`` would compute over all
    of them in any summation order (``_lower_bound``). A u^k not evaluated is NaN in u;
    U is NaN where it is not known (stopped on the bound). With T <= 0 the decision is
    known before any u^k: U >= 0 >= T. An evaluated u^k that is NaN or negative raises
    NumericalError, as in ``expected_utility``; one that was not evaluated is not seen.
    """
    n = len(weights)
    u = np.full(n, math.nan)
    lazy_bound = evaluate == "decision" and bool((weights >= 0).all()) and not math.isnan(threshold)
    if evaluate not in EVALUATE:
        raise ValueError(f"evaluate must be one of {', '.join(EVALUATE)}, not {evaluate!r}")
    if lazy_bound and threshold <= 0:
        return u, math.nan, decide(0.0, threshold)
    bound_ok = lazy_bound and not (0 < threshold < _LAZY_TINY)
    for k in range(n):
        value = float(evaluate_one(k))
        u[k] = value
        if math.isnan(value) or value < 0:
            expected_utility(u[:k + 1], weights[:k + 1])  # raises, naming the position
        if evaluate == "all":
            continue
        if math.isinf(value):
            return u, math.inf, decide(math.inf, threshold)
        if bound_ok and k < n - 1 and _lower_bound(u[:k + 1], weights[:k + 1], n) >= threshold:
            return u, math.nan, True
    expected = expected_utility(u, weights)
    return u, expected, decide(expected, threshold)


def _lower_bound(known: np.ndarray, weights: np.ndarray, n: int) -> float:
    """A lower bound on ``expected_utility`` of n >= len(known) utilities whose first ones are
    ``known`` (finite, >= 0) and the rest >= 0, with weights >= 0, whatever the order in which
    ``np.dot`` sums.

    With u = 2^-53, the exact partial sum P of the known w_k u^k is at most the exact full
    sum S. np.dot computes S as some sum of n products, with or without fused multiply-adds,
    so its result is >= (1 - g) S with g = n u / (1 - n u), and the division by n takes off
    at most another factor (1 - u): U >= (1 - u)(1 - g) S / n. Here fsum of the rounded
    products is <= (1 + u)^2 P, and the factor and the division by n add at most (1 + u)^2:
    the bound is <= (1 + u)^4 (1 - 8 (n + 8) u) P / n, below U for every n (about
    1 - (8 n + 60) u against 1 - (n + 1) u). Valid while no product is subnormal: the caller
    uses it only for T = 0 or T >= 1e-290.
    """
    partial = math.fsum((weights * known).tolist())
    return partial * (1.0 - (n + 8) * 2.0 ** -50) / n


def decide(expected: float, threshold: float) -> bool:
    """Send iff U >= T (an infinite U always passes; Never's T is inf and U is 0); NaN raises."""
    if math.isnan(expected) or math.isnan(threshold):
        raise NumericalError(f"decision: expected utility {expected} or threshold {threshold} is NaN")
    return math.isinf(expected) or expected >= threshold
