"""Evaluating only what a decision needs (``decide_lazily``, ``run_mission(evaluate=...)``): the
same decisions, paths, counts and bits as evaluating everything."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_array_equal

from conftest import SIM_HYPER, corner_invalid, make_field
from msgutil.sim.gp import NumericalError
from msgutil.sim.mission import MissionSpec, run_mission
from msgutil.sim.utility import EVALUATE, decide, decide_lazily, expected_utility, threshold_for

FIELD = make_field(10, 3, extent=(50.0, 50.0), seed=21, invalid=corner_invalid(10))
Q = (0.5, 0.9, 0.99)


def full_decision(u, w, threshold):
    expected = expected_utility(u, w)
    return expected, decide(expected, threshold)


# --- the decision rule ------------------------------------------------------------------------------

values = st.one_of(st.just(0.0), st.just(math.inf), st.floats(0.0, 1e6), st.floats(0.0, 1e-300),
                   st.sampled_from([0.1, 0.2, 0.3, 1.0 / 3.0, 1e-290]))
weights = st.one_of(st.just(1.0), st.just(0.0), st.floats(0.0, 1.0), st.sampled_from([0.5, 0.1, 1.0 / 3.0]))


@st.composite
def cases(draw):
    n = draw(st.integers(1, 7))
    u = np.array(draw(st.lists(values, min_size=n, max_size=n)))
    w = np.array(draw(st.lists(weights, min_size=n, max_size=n)))
    finite = np.where(np.isinf(u), 0.0, u)
    # thresholds at the ties: U itself, every partial U over a prefix, neighbours of both, 0, inf
    prefixes = [float(np.dot(w[:k] * 1.0, finite[:k]) / n) for k in range(1, n + 1)]
    exact = [float(np.dot(w, finite) / n)]
    ties = [t for x in prefixes + exact for t in (x, np.nextafter(x, math.inf), np.nextafter(x, -math.inf))]
    threshold = draw(st.one_of(st.sampled_from(ties), st.just(0.0), st.just(math.inf), st.just(-1.0),
                               st.floats(0.0, 1e6), st.just(1e-295)))
    return u, w, float(threshold)


@settings(max_examples=1500, deadline=None)
@given(cases(), st.sampled_from(EVALUATE))
def test_lazy_and_full_evaluation_decide_alike(case, evaluate):
    """On utilities with ties at T, zeros, infinities and tiny values, every evaluation level sends
    exactly when evaluating everything does; U is the full U wherever it is reported (not NaN), and
    each u^k is the drawn one where it was evaluated and NaN where it was not."""
    u, w, threshold = case
    calls = []

    def evaluate_one(k):
        calls.append(k)
        return u[k]

    got_u, got_expected, got_send = decide_lazily(evaluate_one, w, threshold, evaluate)
    expected, send = full_decision(u, w, threshold)
    assert got_send == send
    assert calls == list(range(len(calls)))  # in teammate order, each at most once
    assert_array_equal(got_u[:len(calls)], u[:len(calls)])
    assert np.isnan(got_u[len(calls):]).all()
    if evaluate == "all":
        assert len(calls) == len(u) and got_expected == expected
    elif evaluate == "infinite":
        assert got_expected == expected  # U is reported: inf, or the exact finite value
        assert len(calls) == len(u) or math.isinf(u[len(calls) - 1])
    elif not math.isnan(got_expected):
        assert got_expected == expected


def test_the_lazy_decision_stops_at_the_first_infinite_utility_and_at_the_bound():
    calls = []

    def values(u):
        def one(k):
            calls.append(k)
            return u[k]
        return one

    u, _, send = decide_lazily(values([1.0, math.inf, 5.0]), np.ones(3), 10.0, "decision")
    assert send and calls == [0, 1] and np.isnan(u[2])
    calls.clear()
    u, expected, send = decide_lazily(values([31.0, 1.0, 5.0]), np.ones(3), 10.0, "decision")
    assert send and calls == [0] and math.isnan(expected)  # 31 / 3 >= 10: known after the first
    calls.clear()
    _, expected, send = decide_lazily(values([30.0, 0.0, 0.0]), np.ones(3), 10.0, "decision")
    assert send and calls == [0, 1, 2] and expected == 10.0  # a tie at T is decided on the full U
    calls.clear()
    _, expected, send = decide_lazily(values([31.0, 1.0, 4.0]), np.ones(3), 10.0, "infinite")
    assert send and calls == [0, 1, 2] and expected == 12.0
    calls.clear()
    _, expected, send = decide_lazily(values([1.0, 2.0, 3.0]), np.ones(3), 0.0, "decision")
    assert send and calls == [] and math.isnan(expected)  # T = 0: U >= 0 sends without any u^j
    calls.clear()
    _, expected, send = decide_lazily(values([1.0, 2.0, 3.0]), np.ones(3), math.inf, "decision")
    assert not send and calls == [0, 1, 2] and expected == 2.0  # Never's T: every u^j is needed


def test_an_evaluated_nan_or_negative_utility_raises():
    with pytest.raises(NumericalError, match="NaN utility"):
        decide_lazily(lambda k: [1.0, math.nan][k], np.ones(2), 100.0, "decision")
    with pytest.raises(NumericalError, match="negative utility"):
        decide_lazily(lambda k: [1.0, -1e-300][k], np.ones(2), 100.0, "decision")
    with pytest.raises(NumericalError, match="negative utility"):
        expected_utility(np.array([1.0, -1.0]), np.ones(2))
    with pytest.raises(ValueError, match="evaluate must be one of"):
        decide_lazily(lambda k: 1.0, np.ones(2), 1.0, "some")


# --- whole missions ----------------------------------------------------------------------------------

def _thresholds():
    cal = run_mission(FIELD, SIM_HYPER, MissionSpec(), "always", Q, 1000, record=("reward", "ego_reward"))
    out = {}
    for name in ("reward", "ego_reward"):
        v = np.array([s[f"U_{name}"] for s in cal.steps], dtype=float)
        out[name] = float(np.percentile(v[np.isfinite(v)], 25))
    return out


THRESHOLDS = _thresholds()


def _same_but_unevaluated(lazy_steps, full_steps):
    """Every step-log value equal, except utilities that the lazy run did not evaluate (NaN);
    returns how many u_<j> it left out."""
    skipped = 0
    assert len(lazy_steps) == len(full_steps)
    for lazy, full in zip(lazy_steps, full_steps):
        assert list(lazy) == list(full)
        for key, value in lazy.items():
            if key == "utility" or key.startswith("u_"):
                if isinstance(value, float) and math.isnan(value) and not math.isnan(full[key]):
                    skipped += key != "utility"
                    continue
            assert (value == full[key]) or (value != value and full[key] != full[key]), key
    return skipped


@pytest.mark.parametrize("handshake", [False, True])
@pytest.mark.parametrize("method", ["action", "reward", "ego_reward", "always", "never", "distance"])
def test_a_mission_is_the_same_whatever_it_evaluates(method, handshake):
    """Paths, counts, RMSE and every decision are identical at every evaluation level; the step log
    differs only where a utility was not evaluated (NaN), and the lazy run does skip some."""
    threshold = threshold_for(method, THRESHOLDS | {"distance": 0.6})
    runs = {level: run_mission(FIELD, SIM_HYPER, MissionSpec(spread_alpha=0.2), method, Q, 3, handshake, threshold,
                               evaluate=level) for level in EVALUATE}
    full = runs["all"]
    for level in ("decision", "infinite"):
        assert runs[level].summary == full.summary
        skipped = _same_but_unevaluated(runs[level].steps, full.steps)
        if level == "infinite":
            assert all(s["utility"] == f["utility"] for s, f in zip(runs[level].steps, full.steps))
        if level == "decision" and method in ("action", "reward", "ego_reward", "always"):
            assert skipped > 0


def test_a_users_method_is_called_only_for_the_teammates_a_decision_needs():
    calls = []

    def mine(ctx, msg, own_before, mate):
        calls.append(msg.step)
        return math.inf if msg.step % 2 else 0.5

    mine.reads_beliefs = False
    spec = MissionSpec(n_robots=4, budget=3)
    lazy = run_mission(FIELD, SIM_HYPER, spec, "mine", Q, 1, threshold=0.4, utilities={"mine": mine},
                       evaluate="decision")
    n_lazy = len(calls)
    calls.clear()
    full = run_mission(FIELD, SIM_HYPER, spec, "mine", Q, 1, threshold=0.4, utilities={"mine": mine})
    assert len(calls) == 3 * 12  # every teammate at every step
    assert lazy.summary == full.summary
    # odd steps: the first teammate's inf decides; even steps: 0.5 p_est(j) / 3 >= 0.4 is never known
    # early, so those need all three
    assert n_lazy == 6 * 1 + 6 * 3
