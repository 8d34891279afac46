"""Summarise out/cells_*.jsonl into out/summary.md (and print it).

Per (reading, hyper): for each method vs Always over the (set, seed) pairs both have:
median of the paired % change of the final quantile RMSE (reading a), % change of the
mean RMSE (reading b), share of pairs whose RMSE changed (|diff| > 1e-9 relative), the
mean attempted messages; and the share of robot planning steps whose tied-best move set
differs from variance-only planning on the same model (and, for R1, from today's variance
term with the mission's hyperparameters).
"""

from __future__ import annotations

import json

import numpy as np

import common

TIE = 1e-9


def load():
    rows = []
    for path in sorted(common.OUT.glob("cells_*.jsonl")):
        rows += [json.loads(line) for line in path.read_text().splitlines()]
    return rows


def pair_stats(rows, reading, hyper, method, only=None):
    base = {(r["quantile_set"], r["seed"]): r for r in rows
            if r["reading"] == reading and r["hyper"] == hyper and r["method"] == "always"}
    other = {(r["quantile_set"], r["seed"]): r for r in rows
             if r["reading"] == reading and r["hyper"] == hyper and r["method"] == method}
    keys = sorted(set(base) & set(other) & (set(base) if only is None else set(only)))
    if not keys:
        return None
    a = np.array([base[k]["rmse"] for k in keys])
    m = np.array([other[k]["rmse"] for k in keys])
    diff = m - a
    diff = np.where(np.abs(diff) <= TIE * np.abs(a), 0.0, diff)
    pct = 100 * diff / a
    return {
        "pairs": len(keys), "sets": sorted({k[0] for k in keys}), "seeds": sorted({k[1] for k in keys}),
        "median_pct": float(np.median(pct)), "mean_pct": float(100 * (m.mean() / a.mean() - 1)),
        "changed": int((diff != 0).sum()), "attempted": float(np.mean([other[k]["attempted"] for k in keys])),
        "paths_changed": int(sum(other[k]["paths"] != base[k]["paths"] for k in keys)),
    }


def main():
    rows = load()
    combos = sorted({(r["reading"], r["hyper"]) for r in rows}, key=lambda c: (["today", "r2", "r1"].index(c[0]), c[1]))
    lines = ["| reading | hyper | method | pairs (sets x seeds) | median paired % change of RMSE vs Always | "
             "% change of mean RMSE vs Always | pairs with RMSE changed | pairs with paths changed | mean attempted |",
             "|---|---|---|---|---:|---:|---:|---:|---:|"]
    r1_pairs = {h: {(r["quantile_set"], r["seed"]) for r in rows if r["reading"] == "r1" and r["hyper"] == h}
                for h in ("fit", "l20")}
    todo = [(reading, hyper, None, reading) for reading, hyper in combos]
    todo += [("today", h, r1_pairs[h], "today (R1's pairs)") for h in ("fit", "l20") if r1_pairs[h]]
    todo += [("r2", h, r1_pairs[h], "r2 (R1's pairs)") for h in ("fit", "l20") if r1_pairs[h]]
    for reading, hyper, only, label in todo:
        for method in ("never", "reward", "action"):
            s = pair_stats(rows, reading, hyper, method, only)
            if s is None or (only is not None and method != "never"):
                continue
            lines.append(f"| {label} | {hyper} | {method} | {s['pairs']} ({len(s['sets'])} x {len(s['seeds'])}) | "
                         f"{s['median_pct']:+.1f}% | {s['mean_pct']:+.1f}% | {s['changed']}/{s['pairs']} | "
                         f"{s['paths_changed']}/{s['pairs']} | {s['attempted']:.1f} |")
    lines += ["", "| reading | hyper | robot planning steps (n > 0) | differ from variance-only (same model) | "
              "differ from today's variance-only | mean cell seconds (always / never / reward / action) |",
              "|---|---|---:|---:|---:|---|"]
    for reading, hyper in combos:
        sel = [r for r in rows if r["reading"] == reading and r["hyper"] == hyper]
        steps = sum(r["plan_steps"] for r in sel)
        secs = " / ".join(
            (f"{np.mean([r['seconds'] for r in sel if r['method'] == m]):.1f}"
             if any(r["method"] == m for r in sel) else "-") for m in ("always", "never", "reward", "action"))
        if reading == "today":
            lines.append(f"| {reading} | {hyper} | - | 0 (d = 0 exactly) | 0 | {secs} |")
            continue
        d = sum(r["plan_differs"] for r in sel)
        dt = sum(r["plan_differs_today"] for r in sel)
        lines.append(f"| {reading} | {hyper} | {steps} | {d} ({100 * d / steps:.0f}%) | {dt} ({100 * dt / steps:.0f}%) | {secs} |")
    text = "\n".join(lines) + "\n"
    (common.OUT / "summary.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
