"""Calibration: pilot survey, hyperparameter fit, thresholds pooled or per quantile set."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from conftest import SIM_HYPER, corner_invalid, make_field
from msgutil import files
from msgutil.experiment import calibration, cells as experiment
from msgutil.numerics import snap
from msgutil.sim.gp import Hyper
from msgutil.sim.mission import MissionSpec

FIELD = make_field(8, 3, extent=(40.0, 40.0), seed=5, invalid=corner_invalid(8))
SPEC = MissionSpec(n_robots=3, budget=3)
SETS = {"low": [0.1, 0.2], "high": [0.9, 0.99]}


@pytest.fixture(scope="module")
def observed():
    return calibration.calibration_utilities(FIELD, SIM_HYPER, SPEC, SETS, seeds=[7, 8])


def test_utilities_are_finite_per_set_and_name(observed):
    assert set(observed) == set(SETS)
    for by_name in observed.values():
        assert set(by_name) == {"reward", "ego_reward"}
        for values in by_name.values():
            assert len(values) and np.isfinite(values).all()


def test_pooled_thresholds_are_the_percentile_of_all_sets(observed):
    pooled = calibration.pooled(observed)
    for name in ("reward", "ego_reward"):
        everything = np.concatenate([observed["low"][name], observed["high"][name]])
        assert_allclose(calibration.thresholds_from(pooled, 25)[name], np.percentile(everything, 25))


def test_no_finite_utility_is_a_clear_error():
    with pytest.raises(ValueError, match="reward"):
        calibration.thresholds_from({"reward": np.array([])}, 25)


def test_read_thresholds_prefers_the_quantile_set_pair(tmp_path):
    path = tmp_path / "thresholds.yaml"
    files.write_yaml(
        {"reward": 1.0, "ego_reward": 2.0, "by_quantile_set": {"high": {"reward": 3.0, "ego_reward": 4.0}}}, path
    )
    assert experiment.read_thresholds(path, "high") == {"reward": 3.0, "ego_reward": 4.0}
    assert experiment.read_thresholds(path, "low") == {"reward": 1.0, "ego_reward": 2.0}
    assert experiment.read_thresholds(path) == {"reward": 1.0, "ego_reward": 2.0}


def test_pilot_survey_measures_distinct_valid_cells_with_noise():
    rows, cols, y = calibration.pilot_survey(FIELD, 0.05, seeds=[1, 2], n_cells=5)
    k = FIELD.footprint
    assert len(y) == 2 * 5 * k * k
    assert FIELD.valid_points()[rows, cols].all()
    residual = y - FIELD.values[rows, cols]
    assert 0.02 < residual.std() < 0.08
    again = calibration.pilot_survey(FIELD, 0.05, seeds=[1, 2], n_cells=5)
    assert_allclose(again[2], y)


def test_fit_recovers_the_length_scale_of_a_gp_sample():
    """Data drawn from the GP prior itself: the ML length scale lands near the truth."""
    from msgutil.sim.gp import Hyper, Lattice

    field = make_field(10, 3, extent=(60.0, 60.0), seed=0)
    truth = Hyper(length_scale_m=8.0, signal_var=0.04, mean=0.3, noise_var=0.05**2)
    lattice = Lattice(field.x_m, field.y_m, truth)
    rng = np.random.default_rng(3)
    cells = [(r, c) for r in range(0, 10, 2) for c in range(0, 10, 2)]
    k = field.footprint
    rows = np.concatenate([np.repeat(np.arange(r * k, r * k + k), k) for r, _ in cells])
    cols = np.concatenate([np.tile(np.arange(c * k, c * k + k), k) for _, c in cells])
    cov = lattice.kernel(rows, cols, rows, cols) + truth.noise_var * np.eye(len(rows))
    y = truth.mean + np.linalg.cholesky(cov) @ rng.standard_normal(len(rows))
    init = Hyper(3.0, 0.01, 0.0, truth.noise_var)
    fitted, lml = calibration.fit_hyper(field, rows, cols, y, truth.noise_var, init, (0.5, 100.0))
    assert 4.0 < fitted.length_scale_m < 16.0
    assert 0.01 < fitted.signal_var < 0.16
    assert abs(fitted.mean - truth.mean) < 0.2
    assert np.isfinite(lml)


def test_profiled_likelihood_is_the_gp_likelihood_at_the_gls_mean():
    from msgutil.sim.gp import Hyper, Lattice, LatticeGP

    rows, cols, y = calibration.pilot_survey(FIELD, 0.05, seeds=[3], n_cells=6)
    hyper = Hyper(6.0, 0.03, 0.0, 0.05**2)
    nll, mean = calibration._profiled_fit(Lattice(FIELD.x_m, FIELD.y_m, hyper), rows, cols, y)
    at_mean = Hyper(6.0, 0.03, mean, 0.05**2)
    model = LatticeGP(Lattice(FIELD.x_m, FIELD.y_m, at_mean)).extend(rows, cols, y)
    assert_allclose(-nll, model.log_marginal_likelihood(), rtol=1e-10)
    # the GLS mean maximises the likelihood over constant means
    for shift in (-0.05, 0.05):
        other = Hyper(6.0, 0.03, mean + shift, 0.05**2)
        assert LatticeGP(Lattice(FIELD.x_m, FIELD.y_m, other)).extend(rows, cols, y).log_marginal_likelihood() < -nll


def _pilot_sq_dist(field, rows, cols):
    x, y = field.x_m[cols], field.y_m[rows]
    return (x[:, None] - x) ** 2 + (y[:, None] - y) ** 2


@pytest.mark.parametrize("log_params", [(np.log(5.0), np.log(0.03)), (np.log(20.0), np.log(0.5))])
def test_profiled_nll_and_its_analytic_gradient(log_params):
    """The NLL equals the lattice GP's profiled NLL; the gradient equals central differences."""
    from msgutil.sim.gp import Hyper, Lattice

    rows, cols, y = calibration.pilot_survey(FIELD, 0.05, seeds=[1, 2], n_cells=6)
    sq_dist, noise_var = _pilot_sq_dist(FIELD, rows, cols), 0.05**2
    nll, grad = calibration.profiled_nll_and_grad(np.array(log_params), sq_dist, y, noise_var)
    lattice = Lattice(FIELD.x_m, FIELD.y_m, Hyper(*np.exp(log_params), 0.0, noise_var))
    assert_allclose(nll, calibration._profiled_fit(lattice, rows, cols, y)[0], rtol=1e-12)
    step = 1e-5
    for i in range(2):
        shift = np.zeros(2)
        shift[i] = step
        up = calibration.profiled_nll_and_grad(np.array(log_params) + shift, sq_dist, y, noise_var)[0]
        down = calibration.profiled_nll_and_grad(np.array(log_params) - shift, sq_dist, y, noise_var)[0]
        assert_allclose(grad[i], (up - down) / (2 * step), rtol=1e-6, atol=1e-7)


def test_fit_reaches_the_optimum_of_a_derivative_free_reference():
    """A tightly converged Nelder-Mead on the lattice GP's own likelihood finds the same optimum."""
    from scipy.optimize import minimize

    from msgutil.sim.gp import Hyper, Lattice

    rows, cols, y = calibration.pilot_survey(FIELD, 0.05, seeds=[1, 2], n_cells=6)
    noise_var = 0.05**2
    fitted, lml = calibration.fit_hyper(FIELD, rows, cols, y, noise_var, Hyper(10.0, 0.05, 0.3, noise_var), (0.5, 200.0))

    def nll(log_params):
        lattice = Lattice(FIELD.x_m, FIELD.y_m, Hyper(*np.exp(log_params), 0.0, noise_var))
        return calibration._profiled_fit(lattice, rows, cols, y)[0]

    start = np.log([fitted.length_scale_m, fitted.signal_var]) + 0.3
    reference = minimize(nll, start, method="Nelder-Mead", options={"xatol": 1e-12, "fatol": 1e-14, "maxiter": 5000})
    assert_allclose([fitted.length_scale_m, fitted.signal_var], np.exp(reference.x), rtol=1e-6)
    assert lml >= -reference.fun - 1e-9


def test_per_teammate_threshold_is_the_percentile_of_every_recorded_u():
    """per_teammate pools each step's finite u^j (N - 1 per step), recorded beside U."""
    from msgutil.sim.mission import run_mission

    observed = calibration.calibration_utilities(FIELD, SIM_HYPER, SPEC, {"high": SETS["high"]}, [7], "per_teammate")
    steps = run_mission(FIELD, SIM_HYPER, SPEC, "always", SETS["high"], 7, record=("reward", "ego_reward")).steps
    for name in ("reward", "ego_reward"):
        u = np.array([step[f"u_{name}_{j}"] for step in steps for j in range(SPEC.n_robots) if j != step["robot"]])
        assert len(u) == len(steps) * (SPEC.n_robots - 1)
        finite = u[np.isfinite(u)]
        assert_allclose(observed["high"][name], finite, rtol=0)
        assert calibration.thresholds_from(observed["high"], 25)[name] == np.percentile(finite, 25)
    # Ego-reward's u^j is the sender's own reward, the same for every teammate: U is p_est-weighted
    ego = [[step[f"u_ego_reward_{j}"] for j in range(SPEC.n_robots) if j != step["robot"]] for step in steps]
    assert all(len(set(row)) == 1 for row in ego)


def test_unknown_statistic_is_a_clear_error():
    with pytest.raises(ValueError, match="thresholds.statistic"):
        calibration.step_utilities([{"utility": 1.0}], "median")


def test_fixed_point_stops_by_the_relative_rule_and_is_deterministic():
    """observe(T) = values scaled by (1 + T): the percentile map T -> p (1 + T) has its fixed
    point at p / (1 - p); the loop stops at the first round that moved T by less than 1 %."""
    base = np.linspace(0.0, 1.0, 101)  # 25th percentile 0.25
    calls = []

    def observe(threshold):
        calls.append(threshold)
        return base * (1 + threshold)

    threshold, rounds = calibration.own_run_threshold(observe, 1.0, 25, rtol=0.01, max_rounds=50)
    assert [r["threshold"] for r in rounds] == calls
    for r in rounds:
        assert_allclose(r["next"], 0.25 * (1 + r["threshold"]), rtol=1e-12)
        assert r["observed"] == 101
    moves = [abs(snap(r["next"]) - r["threshold"]) / r["threshold"] for r in rounds]
    assert moves[-1] < 0.01 and all(m >= 0.01 for m in moves[:-1])
    # every T used is on the snap grid: the next round uses the snapped percentile
    assert all(after["threshold"] == snap(before["next"]) for before, after in zip(rounds, rounds[1:]))
    assert threshold == snap(rounds[-1]["next"]) != rounds[-1]["next"]
    assert abs(threshold - 1 / 3) < 0.01 * threshold
    assert calibration.own_run_threshold(observe, 1.0, 25, rtol=0.01, max_rounds=50) == (threshold, rounds)
    capped, capped_rounds = calibration.own_run_threshold(observe, 1.0, 25, rtol=0.01, max_rounds=2)
    assert len(capped_rounds) == 2 and capped == snap(capped_rounds[-1]["next"])
    with pytest.raises(ValueError, match="own runs"):
        calibration.own_run_threshold(lambda t: np.array([]), 1.0, 25)


def test_own_runs_whose_utilities_equal_the_always_ones_converge_in_one_round():
    """Just below the smallest finite Always-run U, a Reward or Ego-reward robot sends every
    message (by induction every step's state, hence U, is the Always run's): its own runs
    observe the Always-run utilities (to rounding: the recorded utility is computed in
    another order), so the fixed point at the 0th percentile stops after one round."""
    sets, seeds = {"high": SETS["high"]}, [7, 8]
    observed = calibration.pooled(calibration.calibration_utilities(FIELD, SIM_HYPER, SPEC, sets, seeds))
    for method in ("reward", "ego_reward"):
        start = (1 - 1e-6) * observed[method].min()

        def observe(threshold, method=method):
            return calibration.own_run_utilities(FIELD, SIM_HYPER, SPEC, method, sets, seeds, threshold)

        assert_allclose(observe(start), observed[method], rtol=1e-12)
        threshold, rounds = calibration.own_run_threshold(observe, start, 0)
        assert len(rounds) == 1 and rounds[0]["threshold"] == snap(start)
        assert_allclose(threshold, observed[method].min(), rtol=1e-5)  # snapped to 6 significant digits


def test_own_run_thresholds_are_fixed_point_iterates_of_each_method():
    sets, seeds = {"high": SETS["high"]}, [7, 8]
    always = calibration.thresholds_from(
        calibration.pooled(calibration.calibration_utilities(FIELD, SIM_HYPER, SPEC, sets, seeds)), 25
    )
    own, rounds = calibration.own_run_thresholds(FIELD, SIM_HYPER, SPEC, always, sets, seeds, 25)
    assert set(own) == set(rounds) == {"action", "ego_reward", "reward"}
    for method, method_rounds in rounds.items():
        assert method_rounds[0]["threshold"] == snap(always["ego_reward" if method == "ego_reward" else "reward"])
        assert 1 <= len(method_rounds) <= calibration.OWN_MAX_ROUNDS
        last = method_rounds[-1]
        values = calibration.own_run_utilities(FIELD, SIM_HYPER, SPEC, method, sets, seeds, last["threshold"])
        assert last["next"] == np.percentile(values, 25) and own[method] == snap(last["next"])
        for before, after in zip(method_rounds, method_rounds[1:]):
            assert after["threshold"] == snap(before["next"])


def test_read_thresholds_serves_per_method_thresholds(tmp_path):
    from msgutil.sim.utility import threshold_for

    path = tmp_path / "thresholds.yaml"
    files.write_yaml(
        {
            "reward": 1.0, "ego_reward": 2.0, "action": 5.0,
            "by_quantile_set": {"high": {"reward": 3.0, "ego_reward": 4.0, "action": 6.0, "own_rounds": {}}},
        },
        path,
    )
    pooled_, high = experiment.read_thresholds(path), experiment.read_thresholds(path, "high")
    assert pooled_ == {"reward": 1.0, "ego_reward": 2.0, "action": 5.0}
    assert high == {"reward": 3.0, "ego_reward": 4.0, "action": 6.0}
    assert [threshold_for(m, high) for m in ("action", "reward", "ego_reward")] == [6.0, 3.0, 4.0]
    # without its own threshold, Action shares T_rw (the paper)
    assert threshold_for("action", {"reward": 3.0, "ego_reward": 4.0}) == 3.0


@pytest.mark.parametrize("per_set", [False, True])
def test_calibrate_stage_writes_per_method_own_run_thresholds(tmp_path, per_set):
    """runs: own with per_teammate, pooled or per set: thresholds.yaml holds an Action threshold
    and the rounds, and read_thresholds serves them to every cell."""
    from msgutil.stages import calibration as pipeline
    from msgutil.config import validate

    config = validate(
        {
            "mission": {"n_robots": 3, "budget": 3},
            "thresholds": {"runs": "own", "statistic": "per_teammate", "per_quantile_set": per_set},
            "experiment": {"calibration_seeds": [7], "seeds": [0], "controls": []},
        }
    )
    config["experiment"]["quantile_sets"] = {"high": SETS["high"]}
    FIELD.save(tmp_path / "field.npz")
    files.write_yaml(vars(SIM_HYPER), tmp_path / "gp.yaml")
    out = tmp_path / "thresholds.yaml"
    pipeline.calibrate(config, tmp_path / "field.npz", tmp_path / "gp.yaml", out, tmp_path / "utilities.csv")
    data = files.read_yaml(out)
    assert (data["runs"], data["statistic"]) == ("own", "per_teammate")
    entry = data["by_quantile_set"]["high"] if per_set else data
    served = experiment.read_thresholds(out, "high")
    assert set(served) == {"action", "ego_reward", "reward"}
    for method in served:
        rounds = entry["own_rounds"][method]
        assert served[method] == entry[method] == snap(rounds[-1]["next"])
        assert entry["raw"][method] == served[method]  # own-run thresholds are snapped as they are used
        assert 1 <= len(rounds) <= calibration.OWN_MAX_ROUNDS
    always = calibration.thresholds_from(
        calibration.calibration_utilities(FIELD, SIM_HYPER, SPEC, {"high": SETS["high"]}, [7], "per_teammate")["high"],
        25,
    )
    assert entry["own_rounds"]["action"][0]["threshold"] == snap(always["reward"])
    assert entry["own_rounds"]["ego_reward"][0]["threshold"] == snap(always["ego_reward"])


def _fit_config(**gp):
    from msgutil.config import validate

    return validate({"gp": {"pilot_cells": 12} | gp, "experiment": {"calibration_seeds": [7, 8], "seeds": [0]}})


def test_fit_gp_holds_the_fixed_hyperparameters_and_keeps_the_free_fits_others(tmp_path):
    """gp.fixed: the held values as given, the others exactly the free fit's (not a refit)."""
    from msgutil.stages import calibration as pipeline

    FIELD.save(tmp_path / "field.npz")
    pipeline.fit_gp(_fit_config(), tmp_path / "field.npz", tmp_path / "free.yaml")
    pipeline.fit_gp(_fit_config(fixed={"length_scale_m": 20}), tmp_path / "field.npz", tmp_path / "l20.yaml")
    pipeline.fit_gp(_fit_config(fixed={"mean": 0}), tmp_path / "field.npz", tmp_path / "zero.yaml")
    free, l20, zero = (files.read_yaml(tmp_path / f"{n}.yaml") for n in ("free", "l20", "zero"))
    assert "free_fit" not in free and l20["fixed"] == {"length_scale_m": 20}
    assert l20["free_fit"] == zero["free_fit"] == free["raw"]
    assert (l20["length_scale_m"], l20["signal_var"], l20["mean"]) == (20.0, free["signal_var"], free["mean"])
    assert (zero["length_scale_m"], zero["signal_var"], zero["mean"]) == (free["length_scale_m"], free["signal_var"], 0.0)
    assert experiment.read_hyper(tmp_path / "l20.yaml").length_scale_m == 20.0


def test_a_fit_on_a_bound_is_an_error_naming_the_key_unless_held(tmp_path):
    from msgutil.stages import calibration as pipeline

    FIELD.save(tmp_path / "field.npz")
    free = Hyper(3.0, 0.03, 0.3, 1e-4)
    with pytest.raises(ValueError, match=r"config key gp.length_scale_bounds_m: .* ended on its bound"):
        calibration.check_interior(Hyper(0.5, 0.03, 0.3, 1e-4), (0.5, 200.0))
    with pytest.raises(ValueError, match=r"config key gp.fixed.signal_var: .* ended on its bound \(10"):
        calibration.check_interior(Hyper(3.0, 10.0, 0.3, 1e-4), (0.5, 200.0))
    calibration.check_interior(free, (0.5, 200.0))
    calibration.check_interior(Hyper(0.5, 0.03, 0.3, 1e-4), (0.5, 200.0), held={"length_scale_m": 0.5})
    lower = files.read_yaml(_fit_out(pipeline, tmp_path, {}))["length_scale_m"]
    with pytest.raises(ValueError, match="gp.length_scale_bounds_m"):
        _fit_out(pipeline, tmp_path, {"length_scale_bounds_m": [1.5 * lower, 200.0]})
    held = _fit_out(pipeline, tmp_path, {"length_scale_bounds_m": [1.5 * lower, 200.0],
                                         "fixed": {"length_scale_m": 1.5 * lower}})
    assert files.read_yaml(held)["length_scale_m"] == snap(1.5 * lower)


def _fit_out(pipeline, tmp_path, gp):
    out = tmp_path / "gp.yaml"
    pipeline.fit_gp(_fit_config(**gp), tmp_path / "field.npz", out)
    return out


def test_utilities_csv_has_the_bytes_pandas_writes(tmp_path, observed):
    """write_utilities against pandas' to_csv (the writer it replaces), on the observed
    utilities plus the values a float format can trip on: inf, NaN, -0.0, subnormal,
    huge, and a name that needs quoting."""
    import pandas as pd
    from msgutil.stages.calibration import read_utilities, write_utilities

    edge = {"reward": np.array([np.inf, -np.inf, np.nan, -0.0, 5e-324, 1.7976931348623157e308, 0.1 + 0.2])}
    cases = observed | {'odd, "name"': edge}
    write_utilities(cases, tmp_path / "ours.csv")
    frame = pd.concat(
        [pd.DataFrame({"quantile_set": s, "utility": name, "value": values})
         for s, by_name in cases.items() for name, values in by_name.items()],
        ignore_index=True,
    )
    frame.to_csv(tmp_path / "pandas.csv", index=False, float_format="%.17g")
    assert (tmp_path / "ours.csv").read_bytes() == (tmp_path / "pandas.csv").read_bytes()
    back = read_utilities(tmp_path / "ours.csv")
    assert_allclose(back["reward"][-len(edge["reward"]):], edge["reward"], rtol=0, atol=0)
