"""Whole missions: counting bounds, paths, launch, beliefs, common random numbers, determinism,
and the fast simulator against the slow reference (msgutil.sim.reference)."""

import math
from collections import Counter
from functools import cache

import numpy as np
import pytest

from conftest import SIM_HYPER, corner_invalid, make_field
from msgutil.config import subset, validate
from msgutil.sim.gp import Lattice, LatticeGP, SampleMeanGP
from msgutil.sim.mission import MissionSpec, grid_of, launch_cells, pooled_mean, quantile_errors, run_mission
from msgutil.sim.objective import Objective
from msgutil.sim.network import p_estimated, p_success
from msgutil.sim.reference import run_reference_mission
from msgutil.sim.streams import stream
from msgutil.sim.utility import Context, Message, Teammate, decide, expected_utility, get_utility, threshold_for

METHODS = ["action", "always", "ego_reward", "never", "reward"]
Q = (0.5, 0.9, 0.99)
CALIBRATION_SEED = 1000  # disjoint from the mission seeds below
FIELD10 = make_field(10, 3, extent=(50.0, 50.0), seed=21, invalid=corner_invalid(10))
FIELD8 = make_field(8, 3, extent=(40.0, 40.0), seed=2, invalid=corner_invalid(8))
SPECS = {0.2: MissionSpec(spread_alpha=0.2), 0.4: MissionSpec(spread_alpha=0.4)}


@cache
def thresholds(field_name: str) -> dict:
    """T_rw and T_ego as the pipeline calibrates them: 25th percentile of finite U under Always."""
    field = {"10": FIELD10, "8": FIELD8}[field_name]
    cal = run_mission(field, SIM_HYPER, MissionSpec(), "always", Q, CALIBRATION_SEED, record=("reward", "ego_reward"))
    out = {}
    for name in ("reward", "ego_reward"):
        values = np.array([s[f"U_{name}"] for s in cal.steps], dtype=float)
        out[name] = float(np.percentile(values[np.isfinite(values)], 25))
    return out


@cache
def mission(method, seed, handshake, alpha=0.2, field_name="10", reference=False):
    field = {"10": FIELD10, "8": FIELD8}[field_name]
    runner = run_reference_mission if reference else run_mission
    threshold = threshold_for(method, thresholds(field_name))
    return runner(field, SIM_HYPER, SPECS[alpha], method, Q, seed, handshake, threshold, keep_state=True)


CASES = [
    (method, seed, handshake, alpha)
    for method in METHODS
    for seed, alpha in [(1, 0.2), (2, 0.4), (3, 0.2), (4, 0.4)]
    for handshake in (False, True)
    if not (method == "never" and handshake)
]


def triples(rows, cols, y) -> Counter:
    return Counter(zip(np.asarray(rows).tolist(), np.asarray(cols).tolist(), np.asarray(y).tolist()))


def data_of(model) -> Counter:
    return triples(model.rows, model.cols, model.y)


def reached_of(step) -> list[int]:
    return [int(j) for j in step["reached"].split(",")] if step["reached"] else []


def model_from(chunks, lattice):
    if not chunks:
        return LatticeGP(lattice)
    return LatticeGP(lattice).extend(*(np.concatenate(part) for part in zip(*chunks)))


def replay(result, spec, handshake, field, method, quantiles):
    """Rebuild from the step log, paths and first-hand data what every robot must hold.

    Returns (own data per robot, belief data per (i, j), believed cell per (i, j) at the end,
    expected U per step, the utilities u_j recomputed from GPs rebuilt on the replayed data).
    """
    grid = grid_of(field)
    lattice = Lattice(field.x_m, field.y_m, SIM_HYPER)
    ctx = Context(grid, Objective(quantiles, field.valid_points(), spec.objective_c), spec.tie_rtol)
    utility = get_utility(method)
    n, r = spec.n_robots, spec.radius_m
    paths = [[tuple(c) for c in p] for p in result.summary["paths"]]

    def cell_at(j, t):  # j's cell when step t starts
        return paths[j][max(0, (t - j + n - 1) // n)]

    own = [[] for _ in range(n)]
    belief = {(i, j): [] for i in range(n) for j in range(n) if i != j}
    believed = {(i, j): paths[j][0] for i in range(n) for j in range(n) if i != j}
    expected, recomputed = [], []
    for t, step in enumerate(result.steps):
        i, k = t % n, t // n
        before, after = paths[i][k], paths[i][k + 1]
        for j in range(n):
            if j != i and grid.distance(before, cell_at(j, t)) <= r:
                believed[(i, j)] = cell_at(j, t)
        mates = [j for j in range(n) if j != i]
        p_est = np.array([p_estimated(grid.distance(after, believed[(i, j)]), spec.eta, r) for j in mates])
        expected.append(expected_utility(np.array([step[f"u_{j}"] for j in mates]), p_est))
        data = result.firsthand[t]
        msg = Message(i, after, *data)
        own_before = model_from(own[i], lattice)
        recomputed.append(
            {j: utility(ctx, msg, own_before, Teammate(believed[(i, j)], model_from(belief[(i, j)], lattice)))
             for j in mates}
        )  # fmt: skip
        own[i].append(data)
        if step["sent"]:
            reached = reached_of(step)
            for j in mates:
                if j in reached:
                    own[j].append(data)
                    belief[(j, i)].append(data)
                    believed[(j, i)] = after
                if (j in reached) if handshake else grid.distance(after, cell_at(j, t)) <= r:
                    belief[(i, j)].append(data)

    def count(chunks):
        return sum((triples(*c) for c in chunks), Counter())

    return [count(c) for c in own], {key: count(c) for key, c in belief.items()}, believed, expected, recomputed


@pytest.mark.parametrize("method, seed, handshake, alpha", CASES)
def test_mission_invariants(method, seed, handshake, alpha):
    spec = SPECS[alpha]
    field = FIELD10
    grid = grid_of(field)
    n, budget, k = spec.n_robots, spec.budget, field.footprint
    res = mission(method, seed, handshake, alpha)
    steps, summary, robots = res.steps, res.summary, res.robots
    threshold = threshold_for(method, thresholds("10"))

    # counting
    assert len(steps) == n * budget
    assert 0 <= summary["successful"] <= summary["attempted"] <= (n - 1) * n * budget
    assert summary["attempted"] == sum(s["attempted"] for s in steps)
    assert summary["successful"] == sum(s["successful"] for s in steps)
    for t, s in enumerate(steps):
        assert s["step"] == t and s["robot"] == t % n
        assert s["attempted"] == ((n - 1) if s["sent"] else 0)
        reached = reached_of(s)
        assert s["successful"] == len(reached) and len(set(reached)) == len(reached)
        assert all(0 <= j < n and j != s["robot"] for j in reached)
        assert s["sent"] or not reached
        assert math.isnan(s[f"u_{s['robot']}"])
    if method == "always":
        assert summary["attempted"] == (n - 1) * n * budget and all(s["sent"] for s in steps)
    if method == "never":
        assert summary["attempted"] == summary["successful"] == 0 and not any(s["sent"] for s in steps)

    # paths: B + 1 cells, one move per step, valid cells only, matching the step log
    paths = [[tuple(c) for c in p] for p in summary["paths"]]
    assert [r.path for r in robots] == paths
    for p in paths:
        assert len(p) == budget + 1
        assert all(field.cell_valid[c] for c in p)
        assert all(abs(a[0] - b[0]) + abs(a[1] - b[1]) == 1 for a, b in zip(p, p[1:]))
    for t, s in enumerate(steps):
        assert (s["row"], s["col"]) == paths[t % n][t // n + 1]

    # launch: distinct valid cells inside one ceil(alpha G) square
    starts = [p[0] for p in paths]
    side = math.ceil(alpha * field.grid_cells)
    assert starts == launch_cells(field.cell_valid, n, alpha, seed)
    assert len(set(starts)) == n and all(field.cell_valid[c] for c in starts)
    assert np.ptp([c[0] for c in starts]) < side and np.ptp([c[1] for c in starts]) < side

    # first-hand data: the footprint of the cell just reached, noisy around the truth
    for t, (rows, cols, y) in enumerate(res.firsthand):
        expect_rows, expect_cols = grid.points(paths[t % n][t // n + 1])
        assert np.array_equal(rows, expect_rows) and np.array_equal(cols, expect_cols)
        assert len(y) == k * k and np.isfinite(y).all()

    # models and beliefs equal their replay from the log; decisions follow eq. 12-13
    own, belief, believed, expected, recomputed = replay(res, spec, handshake, field, method, Q)
    for i, robot in enumerate(robots):
        assert data_of(robot.model) == own[i]
        assert robot.cell == paths[i][-1]
        assert sorted(robot.mates) == [j for j in range(n) if j != i]
        for j, mate in robot.mates.items():
            assert data_of(mate.model) == belief[(i, j)]
            assert mate.cell == believed[(i, j)]
    for s, u, us in zip(steps, expected, recomputed):
        assert s["utility"] == u or (math.isinf(u) and math.isinf(s["utility"]))
        assert s["sent"] == decide(u, threshold)
        for j, value in us.items():  # the right models (own before the data, beliefs) went in
            assert s[f"u_{j}"] == value or s[f"u_{j}"] == pytest.approx(value, rel=1e-9)

    # Never: every model holds exactly the robot's own N * B ... k^2 first-hand points
    if method == "never":
        for i, robot in enumerate(robots):
            mine = sum((triples(*res.firsthand[t]) for t in range(i, n * budget, n)), Counter())
            assert robot.model.n == budget * k * k and data_of(robot.model) == mine
            assert all(m.model.n == 0 for m in robot.mates.values())

    # handshake: a belief never holds data the teammate does not really hold
    if handshake:
        for i, robot in enumerate(robots):
            for j, mate in robot.mates.items():
                assert not (data_of(mate.model) - data_of(robots[j].model))


def test_without_handshake_beliefs_can_be_wrong():
    """The handshake invariant above has teeth: without it, some belief holds undelivered data."""
    wrong = 0
    for seed in (1, 2, 3, 4):
        res = mission("always", seed, False, 0.2 if seed % 2 else 0.4)
        for i, robot in enumerate(res.robots):
            for j, mate in robot.mates.items():
                wrong += sum((data_of(mate.model) - data_of(res.robots[j].model)).values())
    assert wrong > 0


@pytest.mark.parametrize("seed", [1, 2])
def test_comms_draws_decide_deliveries(seed):
    """Each (step, sender, receiver) delivery is the named comms draw against p(true distance)."""
    spec, grid = SPECS[0.2], grid_of(FIELD10)
    n = spec.n_robots
    for method in ("always", "reward"):
        res = mission(method, seed, False)
        paths = [[tuple(c) for c in p] for p in res.summary["paths"]]
        for t, s in enumerate(res.steps):
            if not s["sent"]:
                continue
            i = s["robot"]
            expected = []
            for j in range(n):
                if j == i:
                    continue
                other = paths[j][max(0, (t - j + n - 1) // n)]
                d = grid.distance(paths[i][t // n + 1], other)
                if stream(seed, "comms", t, i, j).random() < p_success(d, spec.eta, spec.radius_m):
                    expected.append(j)
            assert reached_of(s) == expected


@pytest.mark.parametrize("seed", [1, 3])
def test_common_random_numbers(seed):
    """All methods of one seed share the launch and the noise of each (robot, k-th measurement)."""
    runs = {m: mission(m, seed, False) for m in METHODS}
    base = runs["always"]
    noise = [y - FIELD10.values[r, c] for r, c, y in base.firsthand]
    for m, res in runs.items():
        assert [p[0] for p in res.summary["paths"]] == [p[0] for p in base.summary["paths"]]
        for t, (r, c, y) in enumerate(res.firsthand):
            np.testing.assert_allclose(y - FIELD10.values[r, c], noise[t], rtol=0, atol=1e-15)
    # noise is N(0, 0.05^2): sd within 4 standard errors (sd of a sample sd ~ sd / sqrt(2 m))
    all_noise = np.concatenate(noise)
    assert abs(all_noise.std() - 0.05) <= 4 * 0.05 / math.sqrt(2 * len(all_noise))
    assert abs(all_noise.mean()) <= 4 * 0.05 / math.sqrt(len(all_noise))
    # a different seed draws different noise
    other = mission("always", seed + 10, False)
    assert not np.allclose(other.firsthand[0][2] - FIELD10.values[other.firsthand[0][:2]], noise[0])


def test_always_ignores_the_handshake():
    """Always' decisions and deliveries do not depend on beliefs: identical runs, same comms draws."""
    for seed in (1, 2):
        a, b = mission("always", seed, False), mission("always", seed, True)
        assert {**a.summary, "handshake": None} == {**b.summary, "handshake": None}
        np.testing.assert_equal(a.steps, b.steps)


@pytest.mark.parametrize("method", METHODS)
def test_determinism(method):
    threshold = threshold_for(method, thresholds("10"))
    a = run_mission(FIELD10, SIM_HYPER, MissionSpec(), method, Q, 5, True, threshold)
    b = run_mission(FIELD10, SIM_HYPER, MissionSpec(), method, Q, 5, True, threshold)
    np.testing.assert_equal(a.steps, b.steps)  # NaN == NaN here
    assert a.summary == b.summary


def assert_close_or_equal(fast, slow):
    if not math.isfinite(slow):
        assert fast == slow or (math.isnan(fast) and math.isnan(slow))
    else:
        assert fast == pytest.approx(slow, rel=1e-8, abs=0)


REFERENCE_CASES = [(m, False) for m in METHODS] + [("action", True), ("reward", True)]


@pytest.mark.parametrize("method, handshake", REFERENCE_CASES)
def test_reference_mission_agrees(method, handshake):
    """8 x 8 cells, 3 x 3 footprint: same decisions, counts and paths; utilities to 1e-8."""
    fast = mission(method, 3, handshake, 0.2, "8")
    slow = mission(method, 3, handshake, 0.2, "8", reference=True)
    assert fast.summary["paths"] == slow.summary["paths"]
    for key in ("attempted", "successful"):
        assert fast.summary[key] == slow.summary[key]
    for key in ("rmse",):
        assert fast.summary[key] == pytest.approx(slow.summary[key], rel=1e-8)
    np.testing.assert_allclose(fast.summary["estimates"], slow.summary["estimates"], rtol=1e-8)
    assert fast.summary["truth"] == slow.summary["truth"]
    assert len(fast.steps) == len(slow.steps)
    for f, s in zip(fast.steps, slow.steps):
        for key in ("step", "robot", "row", "col", "sent", "attempted", "successful", "reached"):
            assert f[key] == s[key], (key, f, s)
        for key in [f"u_{j}" for j in range(4)] + ["utility"]:
            assert_close_or_equal(f[key], s[key])
    # the same first-hand data, and models holding the same points
    for (fr, fc, fy), (sr, sc, sy) in zip(fast.firsthand, slow.firsthand):
        assert np.array_equal(fr, sr) and np.array_equal(fc, sc) and np.array_equal(fy, sy)
    for fr, sr in zip(fast.robots, slow.robots):
        assert data_of(fr.model) == data_of(sr.model)


def test_distances_in_cells_are_euclidean_over_cell_indices():
    metres, cells = grid_of(FIELD10), grid_of(FIELD10, "cells")  # FIELD10: 5 m square cells
    assert cells.distance((2, 3), (2, 4)) == 1.0 and cells.distance((2, 3), (3, 3)) == 1.0
    assert cells.distance((0, 0), (3, 4)) == 5.0 and metres.distance((0, 0), (3, 4)) == 25.0
    with pytest.raises(ValueError, match="distance_unit"):
        grid_of(FIELD10, "feet")


@pytest.mark.parametrize("method", ["reward", "action"])
def test_a_mission_in_cells_equals_the_mission_in_metres_rescaled(method):
    """On 5 m cells, r = 3 cells with eta = 2 per cell is r = 15 m with eta = 0.4 per metre:
    every distance, p_success and p_est agree, so the whole mission must."""
    in_cells = MissionSpec(radius_m=3.0, eta=2.0, distance_unit="cells")
    in_metres = MissionSpec(radius_m=15.0, eta=0.4)
    threshold = thresholds("10")["reward"]
    a = run_mission(FIELD10, SIM_HYPER, in_cells, method, Q, 5, threshold=threshold)
    b = run_mission(FIELD10, SIM_HYPER, in_metres, method, Q, 5, threshold=threshold)
    for key in ("attempted", "successful", "paths"):
        assert a.summary[key] == b.summary[key]
    assert 0 < a.summary["successful"] < a.summary["attempted"]
    np.testing.assert_allclose(a.summary["rmse"], b.summary["rmse"], rtol=1e-12)
    np.testing.assert_allclose([s["utility"] for s in a.steps], [s["utility"] for s in b.steps], rtol=1e-12)
    assert [s["reached"] for s in a.steps] == [s["reached"] for s in b.steps]
    # in metres, r = 3 would sense nobody on 5 m cells: the unit matters
    c = run_mission(FIELD10, SIM_HYPER, MissionSpec(radius_m=3.0, eta=2.0), method, Q, 5, threshold=threshold)
    assert c.summary["successful"] != a.summary["successful"] or c.summary["paths"] != a.summary["paths"]


def test_field_error_is_the_rmse_over_valid_points_only():
    """Closed form: the field itself scores 0; a constant offset c on the valid points scores
    |c| whatever the invalid points hold; one wrong valid point of n scores |e| / sqrt(n)."""
    from msgutil.sim.mission import field_error

    valid = FIELD10.valid_points()
    assert field_error(FIELD10.values.copy(), FIELD10) == 0.0
    shifted = np.where(valid, FIELD10.values + 0.125, 1e6)
    assert field_error(shifted, FIELD10) == pytest.approx(0.125, rel=1e-12)
    one = FIELD10.values.copy()
    first = tuple(np.argwhere(valid)[0])
    one[first] += 0.3
    assert field_error(one, FIELD10) == pytest.approx(0.3 / math.sqrt(valid.sum()), rel=1e-12)


def test_a_cells_field_rmse_is_its_pooled_mean_against_the_field():
    """The summary's field_rmse is the field error of eq. 5's pooled mean over its own first-hand
    data, the same pooled mean its quantile RMSE is read from."""
    from msgutil.sim.mission import field_error, pooled_mean, quantile_errors

    result = run_mission(FIELD10, SIM_HYPER, MissionSpec(), "action", Q, 3, threshold=thresholds("10")["reward"],
                         keep_state=True)
    pooled = pooled_mean(Lattice(FIELD10.x_m, FIELD10.y_m, SIM_HYPER), result.firsthand)
    assert result.summary["field_rmse"] == field_error(pooled, FIELD10)
    assert result.summary["rmse"] == quantile_errors(pooled, FIELD10, Q)[2]
    assert 0 < result.summary["field_rmse"] < 1


def test_planner_reads_values_false_is_todays_mission():
    """The default reading, given or left out (the workflow passes the planner section only
    where it is true), runs the mission as before: LatticeGP models, the same cell."""
    cfg = validate({})
    keys = subset(cfg, ["mission", "network", "sensor"])
    assert MissionSpec.from_config(keys) == MissionSpec.from_config(cfg) == MissionSpec.from_config(
        keys | {"planner": {"reads_values": False}})
    assert not MissionSpec.from_config(cfg).reads_values
    threshold = thresholds("10")["reward"]
    a = run_mission(FIELD10, SIM_HYPER, MissionSpec(), "action", Q, 3, threshold=threshold, keep_state=True)
    b = run_mission(FIELD10, SIM_HYPER, MissionSpec(reads_values=False), "action", Q, 3, threshold=threshold)
    assert a.summary == b.summary and a.steps == b.steps
    assert {type(r.model) for r in a.robots} == {LatticeGP}


@pytest.mark.parametrize("method", ["always", "never", "action"])
def test_planner_reads_values_changes_where_robots_go_not_the_final_estimate(method):
    threshold = threshold_for(method, thresholds("10"))
    today = run_mission(FIELD10, SIM_HYPER, MissionSpec(), method, Q, 4, threshold=threshold)
    reads = run_mission(FIELD10, SIM_HYPER, MissionSpec(reads_values=True), method, Q, 4, threshold=threshold,
                        keep_state=True)
    assert {type(r.model) for r in reads.robots} == {SampleMeanGP}
    assert {type(m.model) for r in reads.robots for m in r.mates.values()} == {SampleMeanGP}
    assert reads.summary["paths"] != today.summary["paths"]
    # eq. 5 stays the constant-prior-mean GP of every first-hand measurement
    pooled = pooled_mean(Lattice(FIELD10.x_m, FIELD10.y_m, SIM_HYPER), reads.firsthand)
    assert quantile_errors(pooled, FIELD10, Q)[2] == reads.summary["rmse"]


def test_planner_reads_values_needs_the_lattice_gp():
    with pytest.raises(ValueError, match="reads_values needs gp_class LatticeGP"):
        run_reference_mission(FIELD8, SIM_HYPER, MissionSpec(reads_values=True), "always", Q, 1)
