"""Message utilities (eq. 7-11), expected utility (eq. 12-13) and the decision, against the reference."""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from conftest import SIM_HYPER, corner_invalid, make_field
from msgutil.sim.gp import Lattice, LatticeGP
from msgutil.sim.mission import grid_of
from msgutil.sim.objective import Objective
from msgutil.sim.planner import planning_scores
from msgutil.sim.reference import D_ROUNDING_RTOL, REFERENCE_UTILITIES, DenseGP, reference_greedy_moves
from msgutil.sim.utility import (
    UTILITIES,
    Context,
    Knowledge,
    Message,
    Teammate,
    action,
    always,
    decide,
    ego_reward,
    expected_utility,
    get_utility,
    never,
    reward,
    threshold_for,
)

NAMES = {"action", "always", "ego_reward", "never", "reward"}


def test_registry_names():
    assert set(UTILITIES) == NAMES
    assert set(REFERENCE_UTILITIES) == NAMES
    for name, fn in [("action", action), ("always", always), ("ego_reward", ego_reward),
                     ("never", never), ("reward", reward)]:  # fmt: skip
        assert get_utility(name) is fn


@pytest.mark.parametrize("typo", ["rewrd", "Action", "ego-reward", ""])
def test_typo_lists_valid_names(typo):
    with pytest.raises(ValueError) as err:
        get_utility(typo)
    message = str(err.value)
    assert repr(typo) in message
    for name in NAMES:
        assert name in message


def test_threshold_for():
    thresholds = {"reward": 2.8e-4, "ego_reward": 8.3e-5}
    assert threshold_for("reward", thresholds) == 2.8e-4
    assert threshold_for("action", thresholds) == 2.8e-4
    assert threshold_for("ego_reward", thresholds) == 8.3e-5
    assert threshold_for("always", thresholds) == 0.0
    assert threshold_for("never", thresholds) == math.inf
    assert threshold_for("always", {}) == 0.0 and threshold_for("never", {}) == math.inf
    with pytest.raises(ValueError, match="valid names"):
        threshold_for("rewards", thresholds)


def test_expected_utility_weighting():
    u = np.array([1.0, 2.0, 4.0])
    p = np.array([0.5, 0.25, 0.9])
    assert expected_utility(u, p) == pytest.approx((0.5 * 1 + 0.25 * 2 + 0.9 * 4) / 3, rel=1e-15)
    assert expected_utility(np.zeros(3), p) == 0.0
    # N - 1 is the number of teammates, not the sum of the probabilities
    assert expected_utility(np.array([6.0, 6.0]), np.array([0.5, 0.5])) == pytest.approx(3.0, rel=1e-15)


def test_expected_utility_inf_rule():
    p = np.array([0.5, 0.5, 0.5])
    assert expected_utility(np.array([1.0, math.inf, 0.0]), p) == math.inf
    assert expected_utility(np.array([math.inf] * 3), p) == math.inf
    # an infinite utility sends even where the estimated probability is tiny
    assert expected_utility(np.array([0.0, math.inf]), np.array([0.5, 1e-300])) == math.inf


def test_decide():
    assert decide(1.0, 1.0)  # U >= T sends
    assert decide(1.0 + 1e-12, 1.0)
    assert not decide(1.0 - 1e-12, 1.0)
    assert decide(math.inf, math.inf)  # an infinite U always passes
    assert decide(math.inf, 5.0)
    assert not decide(0.0, math.inf)  # Never: U = 0 against T = inf
    assert decide(0.0, 0.0)  # Always' threshold is 0


# --- utilities against the reference on an 8 x 8-cell, 3 x 3-footprint grid ----------------

FIELD = make_field(8, 3, extent=(40.0, 40.0), seed=11, invalid=corner_invalid(8))
LATTICE = Lattice(FIELD.x_m, FIELD.y_m, SIM_HYPER)
GRID = grid_of(FIELD)
VALID = [tuple(map(int, c)) for c in np.argwhere(FIELD.cell_valid)]
QUANTILE_SETS = [(0.25, 0.5, 0.75), (0.5, 0.9, 0.99), (0.9, 0.95, 0.99)]


def context(quantiles, c=1e-6):
    return Context(GRID, Objective(quantiles, FIELD.valid_points(), c), 1e-9)


def model_of(cells, rng):
    gp = LatticeGP(LATTICE)
    for cell in cells:
        rows, cols = GRID.points(cell)
        gp = gp.extend(rows, cols, FIELD.values[rows, cols] + rng.normal(0, 0.05, len(rows)))
    return gp


def message_at(cell, rng, sender=0):
    rows, cols = GRID.points(cell)
    return Message(sender, cell, rows, cols, FIELD.values[rows, cols] + rng.normal(0, 0.05, len(rows)))


def assert_same_utility(fast, slow):
    if math.isinf(slow):
        assert fast == slow
    else:
        assert fast == pytest.approx(slow, rel=1e-8, abs=0)


cells = st.sampled_from(VALID)


def beyond_the_oracle(model, cell, ctx) -> bool:
    """Whether a candidate move's score is further from the best than the planner's tie
    tolerance (tie_rtol |best|) but within the reference's extra rounding allowance for d
    (reference.D_ROUNDING_RTOL): there the brute-force oracle counts a tie that the planner
    rightly does not, so the two cannot be compared."""
    candidates = GRID.neighbours(cell)
    if not candidates:
        return False
    scores = planning_scores(model, candidates, GRID, ctx.objective)
    best = float(scores.max())
    rounding = 2 * D_ROUNDING_RTOL * float(np.mean(ctx.objective.se(model)))
    gap = best - scores
    return bool(((gap > ctx.tie_rtol * abs(best)) & (gap <= ctx.tie_rtol * abs(best) + rounding)).any())


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    own=st.lists(cells, max_size=6),
    mate_data=st.lists(cells, max_size=6),
    mate_cell=cells,
    msg_cell=cells,
    q=st.sampled_from(QUANTILE_SETS),
    seed=st.integers(0, 2**32 - 1),
)
def test_utilities_equal_reference(own, mate_data, mate_cell, msg_cell, q, seed):
    rng = np.random.default_rng(seed)
    ctx = context(q)
    own_before = model_of(own, rng)
    mate = Teammate(mate_cell, model_of(mate_data, rng))
    msg = message_at(msg_cell, rng)
    if mate.model.n:
        assume(not any(beyond_the_oracle(m, mate_cell, ctx) for m in (mate.model, msg.added_to(mate.model))))
    for name in sorted(NAMES):
        fast = UTILITIES[name](ctx, msg, own_before, mate)
        slow = REFERENCE_UTILITIES[name](ctx, msg, own_before, mate)
        assert_same_utility(fast, slow)
    if mate.model.n:
        assert math.isfinite(reward(ctx, msg, own_before, mate)) and reward(ctx, msg, own_before, mate) > 0
        act = action(ctx, msg, own_before, mate)
        assert math.isinf(act) or act == reward(ctx, msg, own_before, mate)


def test_a_near_tie_beyond_the_oracle_is_recognised():
    """A case hypothesis found: without the message, j's two best moves differ by 1.7e-7
    relative (no tie for the planner, tie_rtol 1e-9), but by less than the reference's
    rounding allowance in absolute terms (the variance term is ~5e-8), so the reference
    calls them tied and Action inf; ``beyond_the_oracle`` must exclude exactly this case."""
    rng = np.random.default_rng(0)
    ctx = context((0.25, 0.5, 0.75))
    own_before = model_of([], rng)
    mate = Teammate((4, 0), model_of([(3, 7), (4, 0)], rng))
    msg = message_at((0, 2), rng)
    assert math.isfinite(action(ctx, msg, own_before, mate))
    assert math.isinf(REFERENCE_UTILITIES["action"](ctx, msg, own_before, mate))
    assert beyond_the_oracle(mate.model, mate.cell, ctx)
    assert not beyond_the_oracle(msg.added_to(mate.model), mate.cell, ctx)


@pytest.mark.parametrize("seed", range(12))
def test_action_changes_and_keeps_moves(seed):
    """Histories biased to the mate's neighbourhood, where the message can flip j's greedy move.

    The fast Action agrees with the reference's brute-force greedy choice, and it is
    infinite exactly when the tied-best move sets differ.
    """
    rng = np.random.default_rng(seed)
    ctx = context(QUANTILE_SETS[seed % 3])
    mate_cell = (4, 4)
    near = GRID.neighbours(mate_cell) + [mate_cell]
    mate_data = [near[i] for i in rng.integers(len(near), size=int(rng.integers(1, 4)))]
    mate = Teammate(mate_cell, model_of(mate_data, rng))
    msg = message_at(near[int(rng.integers(len(near)))], rng)
    fast = action(ctx, msg, LatticeGP(LATTICE), mate)
    slow = REFERENCE_UTILITIES["action"](ctx, msg, LatticeGP(LATTICE), mate)
    assert_same_utility(fast, slow)
    def dense(model):
        return DenseGP(LATTICE, model.rows, model.cols, model.y)

    without = reference_greedy_moves(dense(mate.model), mate_cell, ctx)
    with_msg = reference_greedy_moves(dense(msg.added_to(mate.model)), mate_cell, ctx)
    assert math.isinf(fast) == (without != with_msg)


def test_reward_and_action_inf_without_data():
    rng = np.random.default_rng(0)
    ctx = context((0.5, 0.9, 0.99))
    empty = Teammate((4, 4), LatticeGP(LATTICE))
    msg = message_at((4, 5), rng)
    own = model_of([(3, 3)], rng)
    for fn in (reward, action, REFERENCE_UTILITIES["reward"], REFERENCE_UTILITIES["action"]):
        assert fn(ctx, msg, own, empty) == math.inf
    # ... and finite as soon as the teammate holds data
    mate = Teammate((4, 4), model_of([(2, 2)], rng))
    assert math.isfinite(reward(ctx, msg, own, mate))


@pytest.mark.parametrize("q", QUANTILE_SETS)
def test_ego_reward_finite_at_first_step(q):
    """Before its first measurement a robot's model is the prior (constant mean, se = 0)."""
    rng = np.random.default_rng(1)
    ctx = context(q)
    prior = LatticeGP(LATTICE)
    msg = message_at((5, 5), rng)
    mate = Teammate((4, 4), prior)
    value = ego_reward(ctx, msg, prior, mate)
    assert math.isfinite(value) and value > 0
    after = msg.added_to(prior)
    expected = ctx.objective.se(after).sum() / len(q) + ctx.objective.variance_term(prior, msg.rows, msg.cols)
    assert value == pytest.approx(expected, rel=1e-12)
    assert_same_utility(value, REFERENCE_UTILITIES["ego_reward"](ctx, msg, prior, mate))


def test_constant_baselines():
    rng = np.random.default_rng(2)
    ctx = context((0.25, 0.5, 0.75))
    msg = message_at((5, 5), rng)
    for mate in (Teammate((4, 4), LatticeGP(LATTICE)), Teammate((4, 4), model_of([(4, 4)], rng))):
        assert always(ctx, msg, LatticeGP(LATTICE), mate) == math.inf
        assert never(ctx, msg, LatticeGP(LATTICE), mate) == 0.0


def test_utilities_do_not_mutate_models():
    rng = np.random.default_rng(3)
    ctx = context((0.5, 0.9, 0.99))
    own = model_of([(3, 3), (3, 4)], rng)
    mate = Teammate((4, 4), model_of([(4, 4)], rng))
    msg = message_at((4, 5), rng)
    n_own, n_mate, mean = own.n, mate.model.n, mate.model.mean_lattice.copy()
    for fn in UTILITIES.values():
        fn(ctx, msg, own, mate)
    assert own.n == n_own and mate.model.n == n_mate and mate.cell == (4, 4)
    np.testing.assert_array_equal(mate.model.mean_lattice, mean)


class NoExtend(LatticeGP):
    """A model that fails the test if anything conditions on it."""

    def extend_parts(self, parts):
        raise AssertionError("conditioned although nobody read the model")


def test_knowledge_conditions_only_when_read():
    rng = np.random.default_rng(5)
    msgs = [message_at(cell, rng) for cell in VALID[:3]]
    unread = Knowledge(NoExtend(LATTICE))
    for msg in msgs:
        unread.receive(msg)  # filed, not conditioned on

    known = Knowledge(LatticeGP(LATTICE))
    for msg in msgs:
        known.receive(msg)
    model = known.model
    assert model is known.model  # read twice, built once
    one_by_one = LatticeGP(LATTICE)
    for msg in msgs:
        one_by_one = one_by_one.extend(msg.rows, msg.cols, msg.y)
    np.testing.assert_array_equal(model.y, one_by_one.y)
    rr, cc = np.nonzero(FIELD.valid_points())
    np.testing.assert_allclose(model.mean_lattice, one_by_one.mean_lattice, rtol=1e-10, atol=1e-13)
    np.testing.assert_allclose(model.variance(rr, cc), one_by_one.variance(rr, cc), rtol=1e-9, atol=1e-14)


def test_knowledge_takes_over_the_model_a_utility_built():
    rng = np.random.default_rng(6)
    first = message_at(VALID[0], rng)
    mate = Teammate(VALID[2], model_of([VALID[3]], rng))
    before = mate.model
    hypothetical = first.added_to(before)  # as reward() builds it
    mate.receive(first)
    assert mate.model is hypothetical


def test_knowledge_never_takes_over_past_filed_messages():
    """A message behind a filed one is filed too, even if "model plus message" exists: nothing is dropped."""
    rng = np.random.default_rng(7)
    first, second = message_at(VALID[0], rng), message_at(VALID[1], rng)
    before = model_of([VALID[3]], rng)
    first.added_to(before)
    mate = Teammate(VALID[2], before)
    mate.receive(second)
    mate.receive(first)
    model = mate.model
    assert model.n == before.n + len(second.y) + len(first.y)
    np.testing.assert_array_equal(model.y, np.concatenate([before.y, second.y, first.y]))  # arrival order
