"""Section ``targets`` (PASS/FAIL of each performance target) and the printed summary."""

from __future__ import annotations

from msgutil.bench.setup import SPEEDUP_METHOD, TARGETS
from msgutil.bench.stages import PRIMARY_STAGES


def evaluate_targets(report: dict) -> dict:
    out = {}
    fast = report.get("fast")
    if fast:
        worst = fast["max_median_s"]
        out["cell_median"] = {"target": f"every method's default cell median <= {TARGETS['cell_median_s_max']} s",
                              "value": worst, "pass": worst <= TARGETS["cell_median_s_max"]}
    ref = report.get("reference")
    if ref:
        runs = ref["methods"]
        cell = SPEEDUP_METHOD if SPEEDUP_METHOD in runs else min(runs, key=lambda m: runs[m]["speedup"])
        speedup = runs[cell]["speedup"]
        out["speedup"] = {"target": f"reference / fast >= {TARGETS['speedup_min']:.0f}x on the {cell} cell",
                          "value": speedup, "pass": speedup >= TARGETS["speedup_min"]}
        out["identical"] = {"target": "reference reproduces attempted/successful/paths",
                            "value": ref["identical"], "pass": bool(ref["identical"])}
    dag = report.get("dag")
    if dag and dag.get("ran"):
        ok = bool(dag.get("ok")) and dag["wall_s"] <= TARGETS["dag_s_max"]
        out["dag"] = {"target": f"full default DAG <= {TARGETS['dag_s_max']:.0f} s (and succeeds)",
                      "value": dag["wall_s"], "pass": ok}
    stages = report.get("pipeline")
    if stages:
        out["critical_path"] = {"target": f"fit_gp + calibrate <= {TARGETS['critical_path_s_max']:.0f} s",
                                "value": stages["critical_path_s"],
                                "pass": stages["critical_path_s"] <= TARGETS["critical_path_s_max"]}
    if dag and dag.get("ran") and dag.get("ok") and dag.get("ratio_to_ideal") is not None:
        ratio = dag["ratio_to_ideal"]
        out["dag_efficiency"] = {
            "target": f"DAG wall <= {TARGETS['dag_efficiency_max']} x its ideal "
                      "(max of the critical path and the jobs' run times / cores)",
            "value": ratio, "pass": ratio <= TARGETS["dag_efficiency_max"]}
    rss = report.get("rss")
    if rss:
        out["rss"] = {"target": f"peak RSS of one cell <= {TARGETS['rss_mb_max']:.0f} MB",
                      "value": rss["peak_rss_mb"], "pass": rss["peak_rss_mb"] <= TARGETS["rss_mb_max"]}
    scaling = report.get("scaling")
    if scaling:
        worst = max(e["steps_at_fixed_n"]["b"] for e in scaling["exponents"].values())
        out["steps_exponent"] = {"target": f"growth exponent in steps at fixed N <= {TARGETS['steps_exponent_max']}",
                                 "value": worst, "pass": worst <= TARGETS["steps_exponent_max"]}
    return out


def summary_text(report: dict) -> str:
    lines = []
    m = report["machine"]
    lines.append(f"msgutil bench ({'tiny' if report['tiny'] else 'full'}) on {m['cpu_model']}, {m['cores']} cores, "
                 f"numpy {m['versions']['numpy']}, scipy {m['versions']['scipy']}, {m['date']}, "
                 f"load avg {m['loadavg_start'][0]:.2f} -> {report['loadavg_end'][0]:.2f}")
    if "fast" in report:
        f = report["fast"]
        lines.append(f"\nfast default cell (median of {f['repeats']}):")
        for name, v in f["methods"].items():
            lines.append(f"  {name:<11} {v['median_s']:8.3f} s   (min {v['min_s']:.3f}, attempted {v['attempted']})")
        lines.append(f"  median over methods {f['median_over_methods_s']:.3f} s, worst {f['max_median_s']:.3f} s")
    if "reference" in report:
        r = report["reference"]
        lines.append("\nreference (scikit-learn refit + dense prediction) on the same cells:")
        for name, v in r["methods"].items():
            lines.append(f"  {name:<11} {v['seconds']:8.1f} s   speed-up {v['speedup']:.0f}x   identical {v['identical']}")
    if "stages" in report:
        lines.append("\nstage breakdown (inclusive s / % of mission; nested, see JSON note):")
        for name, v in report["stages"]["methods"].items():
            parts = ", ".join(f"{k} {v['stages'][k]['inclusive_s']:.3f} ({v['stages'][k]['inclusive_pct']:.0f}%)"
                              for k in PRIMARY_STAGES)
            lines.append(f"  {name:<11} mission {v['mission_s']:.3f} s: {parts}")
    if "scaling" in report:
        s = report["scaling"]
        lines.append("\nscaling (seconds per mission):")
        lines.append("  method   N   B  steps  seconds  spread_alpha")
        for r in s["rows"]:
            lines.append(f"  {r['method']:<7} {r['n_robots']:>2} {r['budget']:>3} {r['steps']:>6} {r['seconds']:>8.2f}"
                         f"  {r['spread_alpha']}{' (raised)' if r['spread_alpha_raised'] else ''}")
        for name, e in s["exponents"].items():
            lines.append(f"  {name:<7} b(steps, N={e['steps_at_fixed_n']['n_robots']} fixed) = "
                         f"{e['steps_at_fixed_n']['b']:.2f};  b(steps, B={e['steps_at_fixed_budget']['budget']} "
                         f"fixed, vs N) = {e['steps_at_fixed_budget']['b']:.2f}")
    if "rss" in report:
        r = report["rss"]
        lines.append(f"\npeak RSS of one cell: {r['peak_rss_mb']:.0f} MB (after setup {r['baseline_rss_mb']:.0f} MB)")
    if "blas" in report:
        b = report["blas"]
        lines.append(f"\nBLAS threads ({b['method']} cell, {b['repeats_per_process']} cells per process):")
        for t, v in b["alone"].items():
            lines.append(f"  alone, {t} thread(s): median {v['median_s']:.3f} s per cell")
        for t, v in b["parallel_2_processes"].items():
            lines.append(f"  2 processes x {t} thread(s): wall {v['wall_s']:.2f} s, per-cell medians "
                         + ", ".join(f"{x:.3f}" for x in v["per_process_median_s"]))
    if "dag" in report:
        d = report["dag"]
        if d.get("ran"):
            lines.append(f"\nfull DAG: {d.get('wall_s', float('nan')):.1f} s, ok {d.get('ok')} "
                         f"({d.get('n_cells', '?')} cells, {d.get('n_result_files', '?')} files)")
            if "ideal" in d:
                i = d["ideal"]
                lines.append(f"  ideal {i['ideal_s']:.1f} s = max(critical path {i['critical_path_s']:.1f} s, "
                             f"{i['total_run_s']:.1f} s of job run time / {i['cores']}); "
                             f"wall / ideal {d['ratio_to_ideal']:.2f}")
        else:
            lines.append(f"\nfull DAG: not run ({d.get('error', '')})")
    lines.append("\ntargets:")
    for name, t in report["targets"].items():
        value = t["value"]
        shown = f"{value:.3g}" if isinstance(value, float) else str(value)
        lines.append(f"  {'PASS' if t['pass'] else 'FAIL'}  {t['target']}  (measured {shown})")
    return "\n".join(lines)
