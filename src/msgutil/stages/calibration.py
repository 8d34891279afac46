"""The pipeline's calibration stages as functions of (config, input paths, output paths).

Snakemake's scripts call these; the data stages are ``msgutil.stages.data``'s, the cell jobs
call ``experiment.simulate_batch``, collecting is ``msgutil.stages.cells``'s, and the
tables, statistics, figures and reports are ``msgutil.stages.outputs``'s, so the jobs on the
critical path (scene, field, fit_gp, calibrate) import no plotting or statistics code.
Each stage receives only the configuration keys its rule passes
(workflow/rules/common.smk, RULE_KEYS), as a nested dict of the configuration's shape.
"""

from __future__ import annotations

import csv
import math

import numpy as np

from msgutil import numerics
from msgutil.data.field import Field
from msgutil.experiment import calibration, cells as experiment
from msgutil.files import atomic_path, read_yaml, write_yaml
from msgutil.sim.gp import Hyper
from msgutil.sim import controls as control_methods
from msgutil.sim.mission import MissionSpec
from msgutil.sim.utility import THRESHOLD_NAMES


def fit_gp(config: dict, field_npz, out_yaml, choice_yaml=None) -> None:
    """GP hyperparameters: the pilot-survey fit (gp.source: fit) or the config's fixed values.

    With gp.fixed, the listed hyperparameters are held at their values and the others are
    the free fit's (``free_fit`` in the file). A fitted value that is not held and ended on
    a bound of the search raises ValueError naming the key (``calibration.check_interior``).

    With ``choice_yaml`` (match_team's output) its chosen ``gp_fixed`` values are held too.
    gp.yaml holds them snapped (``numerics.snap``), which every consumer reads, and the
    unsnapped values under ``raw``.
    """
    fld = Field.load(field_npz)
    noise_sd, gp = config["sensor"]["noise_sd"], dict(config["gp"])
    if choice_yaml:
        gp["fixed"] = gp["fixed"] | read_yaml(choice_yaml)["gp_fixed"]
    hyper = experiment.hyper_from_config(config)
    record = {"source": gp["source"]}
    if gp["source"] == "fit":
        seeds = config["experiment"]["calibration_seeds"]
        rows, cols, y = calibration.pilot_survey(fld, noise_sd, seeds, gp["pilot_cells"])
        bounds = gp["length_scale_bounds_m"]
        free, lml = calibration.fit_hyper(fld, rows, cols, y, noise_sd**2, hyper, bounds)
        calibration.check_interior(free, bounds, held=gp["fixed"])
        hyper = Hyper(**(vars(free) | gp["fixed"]))
        record |= {"log_marginal_likelihood": lml, "pilot_points": int(len(y)), "calibration_seeds": list(seeds)}
        record |= {"fixed": dict(gp["fixed"]), "free_fit": vars(free)} if gp["fixed"] else {}
    raw = vars(hyper)
    write_yaml(record | numerics.snap_all(raw) | {"raw": raw}, out_yaml)


def calibrate(config: dict, field_npz, gp_yaml, out_yaml, out_utilities) -> None:
    """Thresholds at the configured percentile of the utilities observed with every message
    sent (thresholds.statistic: expected U or every teammate's u^j), and with
    thresholds.runs: own each method's fixed point on its own runs.

    thresholds.yaml holds the pooled thresholds (top-level reward, ego_reward, plus action
    with runs: own) and, with thresholds.per_quantile_set, the same per quantile set under
    by_quantile_set; own_rounds records each fixed-point iteration. Every threshold a cell
    reads is snapped (``numerics.snap``); ``raw`` beside it holds the unsnapped values and
    ``calibrated`` the unsnapped percentiles; with users' methods, method_sources holds the
    hash of each one's source (experiment.custom_method_sources, which the workflow passes).
    The utilities CSV holds the Always-run observations.
    """
    exp, th = config["experiment"], config["thresholds"]
    fld, hyper, spec = Field.load(field_npz), experiment.read_hyper(gp_yaml), MissionSpec.from_config(config)
    sets, seeds = exp["quantile_sets"], exp["calibration_seeds"]
    controls = experiment.calibrated_controls(config)
    observed = calibration.calibration_utilities(
        fld, hyper, spec, sets, seeds, th["statistic"], controls, exp["custom_methods"]
    )
    all_sets = calibration.pooled(observed)
    calibrated = calibration.thresholds_from(all_sets, th["percentile"])
    # thresholds.source: fixed fixes the paper's T_rw and T_ego; the controls' are always calibrated
    chosen = calibrated if th["source"] == "calibrate" else calibrated | {name: th[name] for name in THRESHOLD_NAMES}
    record = {
        "controls": controls,
        "source": th["source"],
        "percentile": th["percentile"],
        "per_quantile_set": th["per_quantile_set"],
        "statistic": th["statistic"],
        "runs": th["runs"],
        "calibrated": calibrated,
        "observed_count": {name: int(len(v)) for name, v in all_sets.items()},
    }
    if exp.get("custom_method_sources"):  # what load_run compares the importable code with
        record["method_sources"] = dict(exp["custom_method_sources"])

    if th["per_quantile_set"]:
        record["by_quantile_set"] = {}
        for set_name, by_name in observed.items():
            per_set = calibration.thresholds_from(by_name, th["percentile"])
            if th["runs"] == "own":
                own, rounds = calibration.own_run_thresholds(
                    fld, hyper, spec, per_set, {set_name: sets[set_name]}, seeds, th["percentile"], th["statistic"]
                )
                per_set |= own | {"own_rounds": rounds}
            record["by_quantile_set"][set_name] = _snapped(per_set)
    elif th["runs"] == "own":
        own, record["own_rounds"] = calibration.own_run_thresholds(
            fld, hyper, spec, calibrated, sets, seeds, th["percentile"], th["statistic"]
        )
        chosen = chosen | own
    write_yaml(record | _snapped(chosen), out_yaml)
    write_utilities(observed, out_utilities)


def write_utilities(observed: dict, out_csv) -> None:
    """The utilities CSV: a row (quantile_set, utility, value) per observation of
    ``observed`` ({set: {utility: (m,) values}}), values as ``%.17g`` and NaN empty, the
    bytes of pandas' ``to_csv(index=False, float_format="%.17g")`` without importing pandas
    (0.3 s of the calibrate job's start-up)."""
    with atomic_path(out_csv) as tmp, open(tmp, "w", newline="") as out:
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(["quantile_set", "utility", "value"])
        for set_name, by_name in observed.items():
            for name, values in by_name.items():
                writer.writerows([set_name, name, "" if math.isnan(v) else "%.17g" % v] for v in values)


def _snapped(thresholds: dict) -> dict:
    """{name: snapped T} for every float of ``thresholds``, plus ``raw``: the unsnapped ones."""
    raw = {name: value for name, value in thresholds.items() if isinstance(value, float)}
    return thresholds | numerics.snap_all(raw) | {"raw": raw}


def read_utilities(path) -> dict:
    """{utility name: (m,) observed values over all quantile sets} from calibrate's CSV."""
    import pandas as pd  # noqa: PLC0415 - fit_gp and calibrate, on the critical path, never need it

    frame = pd.read_csv(path)
    return {name: group["value"].to_numpy(dtype=float) for name, group in frame.groupby("utility", sort=True)}


def frontier_thresholds(utilities_csv, percentile: float, out_yaml) -> None:
    """Thresholds at ``percentile`` of the calibration utilities (pooled over quantile sets).

    Percentile 0 is T = 0, the unrestricted end of the sweep (every utility is >= 0, so
    every message is sent, as by Always), not the smallest utility the calibration runs
    happened to observe; 100 is the largest finite one.
    """
    chosen = calibration.thresholds_from(read_utilities(utilities_csv), percentile)
    if percentile == 0:
        chosen = dict.fromkeys(chosen, 0.0)
    controls = sorted(set(chosen) - set(THRESHOLD_NAMES))
    write_yaml({"source": "frontier", "percentile": percentile, "controls": controls} | _snapped(chosen), out_yaml)


def frontier_control_thresholds(utilities_csv, methods, out_yaml) -> None:
    """The thresholds of the frontier's dense control settings ``methods`` (names of
    ``msgutil.sim.controls``) from distance's calibration utilities, and ``percentile_of``:
    each setting's percentile of them, for distance at its atom the share it would not
    send in expectation."""
    chosen, percentile_of = _dense_control_thresholds(read_utilities(utilities_csv).get("distance", ()), methods)
    record = {"source": "frontier", "percentile": None, "controls": sorted(chosen), "percentile_of": percentile_of}
    write_yaml(record | _snapped(chosen), out_yaml)


def _dense_control_thresholds(distance, methods) -> tuple[dict, dict]:
    """({setting: T}, {setting: percentile}) of the dense control settings ``methods`` from
    distance's calibration utilities ``distance`` (m,): distance_q<pct> at that percentile,
    distance_a<100 s> at the smallest value; random_p<100 p> has T = 1 - p by its name."""
    out, percentile_of = {}, {}
    for method in methods:
        pct, s, p = (control_methods.distance_percentile(method), control_methods.send_at_atom(method),
                     control_methods.random_probability(method))
        if pct is not None:
            out[method] = float(np.percentile(distance, pct))
            percentile_of[method] = pct
        elif s is not None:
            atom = float(np.min(distance))
            above, at = int(np.sum(distance > atom)), int(np.sum(distance == atom))
            out[method] = atom
            percentile_of[method] = numerics.snap(100 * (1 - (above + s * at) / len(distance)))
        elif p is not None:
            percentile_of[method] = round(100 * (1 - p), 6)
    return out, percentile_of
