"""Property-based tests (hypothesis): network counts and probabilities, expected-utility
aggregation and the decision, and the planner's moves."""

import math

import numpy as np
from conftest import SIM_HYPER, make_field
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from msgutil.data.field import discretise
from msgutil.sim.gp import Lattice, LatticeGP
from msgutil.sim.mission import MissionSpec, grid_of, run_mission
from msgutil.sim.network import delivered, p_estimated, p_success
from msgutil.sim.objective import Objective
from msgutil.sim.planner import MOVES, plan
from msgutil.sim.utility import decide, expected_utility

etas = st.floats(0.01, 5.0)
radii = st.floats(1.0, 100.0)
distances = st.floats(0.0, 500.0)
SLOW = settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])


# --- network ---------------------------------------------------------------------------------


@given(etas, radii, distances, distances)
def test_p_success_is_a_decreasing_probability(eta, r, d1, d2):
    p1, p2 = float(p_success(d1, eta, r)), float(p_success(d2, eta, r))
    assert 0.0 <= p1 <= 1.0 and 0.0 <= p2 <= 1.0
    if d1 <= d2:
        assert p1 >= p2


@given(etas, radii, st.floats(0.0, 50.0))
def test_p_success_is_symmetric_about_the_radius(eta, r, x):
    assert math.isclose(float(p_success(r + x, eta, r) + p_success(r - x, eta, r)), 1.0, rel_tol=1e-12)


@given(etas, radii, distances)
def test_p_estimated_is_optimistic_beyond_the_radius(eta, r, d):
    p = p_estimated(d, eta, r)
    assert p >= 0.5 - 1e-12
    assert p == float(p_success(min(d, r), eta, r))


@given(st.floats(0.0, 1.0, exclude_max=True), etas, radii, distances)
def test_delivered_iff_the_draw_is_below_p_success(u, eta, r, d):
    assert delivered(u, d, eta, r) == (u < float(p_success(d, eta, r)))


@SLOW
@given(
    n_robots=st.integers(1, 4),
    budget=st.integers(1, 3),
    seed=st.integers(0, 10_000),
    method=st.sampled_from(["always", "never", "ego_reward"]),
    threshold=st.floats(0.0, 1e-3),
    handshake=st.booleans(),
    radius=st.floats(1.0, 60.0),
)
def test_mission_message_counts(n_robots, budget, seed, method, threshold, handshake, radius):
    """Per step: attempted is N-1 or 0, reached is a set of distinct teammates; totals add up."""
    spec = MissionSpec(n_robots=n_robots, budget=budget, radius_m=radius, spread_alpha=0.5)
    t = None if method in ("always", "never") else threshold
    result = run_mission(make_field(5, 2), SIM_HYPER, spec, method, [0.5], seed, handshake, t)
    steps, summary = result.steps, result.summary
    assert len(steps) == n_robots * budget
    for step in steps:
        reached = [int(j) for j in step["reached"].split(",")] if step["reached"] else []
        assert step["attempted"] == ((n_robots - 1) if step["sent"] else 0)
        assert step["successful"] == len(reached) == len(set(reached))
        assert step["robot"] not in reached and all(0 <= j < n_robots for j in reached)
    assert summary["attempted"] == sum(s["attempted"] for s in steps)
    assert summary["successful"] == sum(s["successful"] for s in steps)
    assert 0 <= summary["successful"] <= summary["attempted"] <= (n_robots - 1) * n_robots * budget
    if method == "always":
        assert summary["attempted"] == (n_robots - 1) * n_robots * budget
    if method == "never":
        assert summary["attempted"] == 0


# --- expected utility and the decision ---------------------------------------------------------

finite_u = st.floats(0.0, 1e6)
probabilities = st.floats(0.0, 1.0)


@st.composite
def utilities_and_p(draw, allow_inf=False):
    n = draw(st.integers(1, 6))
    element = st.one_of(finite_u, st.just(math.inf)) if allow_inf else finite_u
    u = np.array(draw(st.lists(element, min_size=n, max_size=n)))
    p = np.array(draw(st.lists(probabilities, min_size=n, max_size=n)))
    return u, p


@given(utilities_and_p(allow_inf=True), st.floats(0.0, 1e9) | st.just(math.inf))
def test_any_infinite_utility_sends(up, threshold):
    u, p = up
    expected = expected_utility(u, p)
    if np.isinf(u).any():
        assert expected == math.inf and decide(expected, threshold)
    else:
        assert math.isclose(expected, float(np.dot(p, u) / len(u)), rel_tol=1e-12, abs_tol=1e-300)


@given(utilities_and_p(), st.floats(0.0, 1e7), st.floats(0.0, 1e7))
def test_decision_is_monotone_in_the_threshold(up, t1, t2):
    expected = expected_utility(*up)
    low, high = sorted((t1, t2))
    if decide(expected, high):
        assert decide(expected, low)
    assert decide(expected, 0.0) and not decide(expected, expected + 1.0 + abs(expected))


@given(utilities_and_p(), st.floats(0.0, 1e3))
def test_expected_utility_is_monotone_in_each_utility(up, bump):
    u, p = up
    raised = u.copy()
    raised[0] += bump
    assert expected_utility(raised, p) >= expected_utility(u, p)


# --- planner -------------------------------------------------------------------------------------


@st.composite
def planner_cases(draw):
    g = draw(st.integers(2, 6))
    valid = np.array(draw(st.lists(st.booleans(), min_size=g * g, max_size=g * g))).reshape(g, g)
    valid[draw(st.integers(0, g - 1)), draw(st.integers(0, g - 1))] = True
    cells = [tuple(int(v) for v in c) for c in np.argwhere(valid)]
    cell = draw(st.sampled_from(cells))
    n_obs = draw(st.integers(0, 3))
    observed = [draw(st.sampled_from(cells)) for _ in range(n_obs)]
    return valid, cell, observed, draw(st.integers(0, 1000))


@SLOW
@given(planner_cases())
def test_planner_moves_to_a_valid_neighbour_or_stays(case):
    valid, cell, observed, seed = case
    k, g = 2, valid.shape[0]
    image = np.where(np.repeat(np.repeat(valid, k, 0), k, 1), np.linspace(0, 1, (g * k) ** 2).reshape(g * k, -1), np.nan)
    fld = discretise(image, g, k, (40.0, 40.0))
    grid = grid_of(fld)
    gp = LatticeGP(Lattice(fld.x_m, fld.y_m, SIM_HYPER))
    for c in observed:
        rows, cols = grid.points(c)
        gp = gp.extend(rows, cols, fld.values[rows, cols])
    objective = Objective([0.5], fld.valid_points(), 1e-6)
    nxt = plan(gp, cell, grid, objective, 1e-9, lambda: np.random.default_rng(seed))
    moves = [(cell[0] + dr, cell[1] + dc) for dr, dc in MOVES]
    valid_moves = [m for m in moves if 0 <= m[0] < g and 0 <= m[1] < g and valid[m]]
    if valid_moves:
        assert nxt in valid_moves
    else:
        assert nxt == cell
