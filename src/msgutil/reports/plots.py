"""The paper's figures from analysis frames (see ``msgutil.stats.analysis``).

Every function takes a path stem and writes ``<stem>.pdf`` and ``<stem>.png``.
Figures are built on ``matplotlib.figure.Figure`` (no pyplot state, Agg
rendering) inside one fixed style; PDF creation dates and the PNG software tag
are dropped, and point jitter uses a fixed RNG, so reruns give identical files.
Methods always appear in the paper's order with a fixed colour each.
"""

from __future__ import annotations

import re
from pathlib import Path

import matplotlib
import numpy as np
import pandas as pd
import seaborn as sns
from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from msgutil.files import atomic_path
from msgutil.stats.analysis import (
    format_number,
    DISPLAY_NAMES,
    handshake_pairs,
    method_order,
    percent_change_vs_always,
)
from msgutil.stats.frontier import ERROR_COLUMNS

matplotlib.use("Agg")

METHOD_COLOURS = {  # from seaborn's "colorblind" palette; Always (the baseline) in grey
    "action": "#0173b2",
    "always": "#949494",
    "ego_reward": "#029e73",
    "never": "#d55e00",
    "reward": "#cc78bc",
}
ROBOT_COLOURS = sns.color_palette("tab10", 10).as_hex()
ATTEMPTED_COLOUR = "tab:blue"
SUCCESSFUL_COLOUR = "tab:orange"
STYLE = {
    **sns.axes_style("whitegrid"),
    **sns.plotting_context("paper", font_scale=1.2),
    "savefig.bbox": "tight",
    "pdf.fonttype": 42,
}
PNG_DPI = 150


# The controls: two more colours of the colour-blind palette (dashed on the frontier).
CONTROL_COLOURS = {"distance": "#de8f05", "random": "#56b4e9"}


def _colour(method: str) -> str:
    return METHOD_COLOURS.get(method, CONTROL_COLOURS.get(method, "0.4"))


def _save(fig: Figure, stem) -> tuple[Path, Path]:
    """Write ``fig`` to ``<stem>.pdf`` and ``<stem>.png`` reproducibly."""
    stem = Path(stem)
    pdf, png = stem.with_suffix(".pdf"), stem.with_suffix(".png")
    with atomic_path(pdf) as tmp:
        fig.savefig(tmp, metadata={"CreationDate": None})
    with atomic_path(png) as tmp:
        fig.savefig(tmp, dpi=PNG_DPI, metadata={"Software": None})
    return pdf, png


def _figure(**kwargs) -> Figure:
    return Figure(layout="constrained", **kwargs)


def _box_strip(ax, data: pd.DataFrame, value: str, order: list[str]) -> None:
    """Box per method (no fliers) with every observation as a jittered point."""
    groups = [data.loc[data["method"] == m, value].to_numpy(dtype=float) for m in order]
    boxes = ax.boxplot(groups, positions=range(len(order)), widths=0.55, showfliers=False,
                       patch_artist=True, medianprops={"color": "black"})
    rng = np.random.default_rng(0)
    for i, (method, y, box) in enumerate(zip(order, groups, boxes["boxes"])):
        box.set(facecolor=_colour(method), alpha=0.45)
        x = i + rng.uniform(-0.15, 0.15, size=len(y))
        ax.scatter(x, y, s=14, color=_colour(method), edgecolor="0.2", linewidth=0.4, zorder=3)
    ax.set_xticks(range(len(order)), [DISPLAY_NAMES.get(m, m) for m in order])
    ax.set_xlabel("")


def tradeoff(cells: pd.DataFrame, stem) -> tuple[Path, Path]:
    """Network load vs task performance against Always (paper Fig. comms-tradeoff).

    Top: per-pair % decrease in attempted transmissions (higher is better);
    bottom: per-pair % increase in final RMSE (lower is better).
    """
    load = percent_change_vs_always(cells, "attempted", decrease=True).dropna(subset=["pct_change"])
    error = percent_change_vs_always(cells, "rmse").dropna(subset=["pct_change"])
    order = method_order(load["method"])
    with matplotlib.rc_context(STYLE):
        fig = _figure(figsize=(6.0, 6.0))
        top, bottom = fig.subplots(2, 1, sharex=True)
        _box_strip(top, load, "pct_change", order)
        top.set_ylabel("Decrease in attempted\ntransmissions (%)")
        top.set_title("Network load vs Always (higher is better)")
        _box_strip(bottom, error, "pct_change", order)
        bottom.set_ylabel("Increase in final\nRMSE (%)")
        bottom.set_title("Estimation error vs Always (lower is better)")
        for ax in (top, bottom):
            ax.axhline(0, color="0.3", linewidth=0.8, zorder=1)
        return _save(fig, stem)


def cumulative_load(series: pd.DataFrame, stem) -> tuple[Path, Path]:
    """Mean cumulative attempted transmissions vs planning step, one line per method.

    ``series`` is ``analysis.step_series`` output.
    """
    with matplotlib.rc_context(STYLE):
        fig = _figure(figsize=(6.0, 3.6))
        ax = fig.subplots()
        for method in method_order(series["method"]):
            s = series[series["method"] == method]
            ax.plot(s["step"], s["cumulative_attempted"], color=_colour(method),
                    linewidth=1.8, label=DISPLAY_NAMES.get(method, method))
        ax.set_xlabel("Planning step (one robot's turn)")
        ax.set_ylabel("Cumulative attempted\ntransmissions")
        ax.set_xlim(series["step"].min(), series["step"].max())
        ax.legend(frameon=True)
        return _save(fig, stem)


def transmissions_over_time(series: pd.DataFrame, stem) -> tuple[Path, Path]:
    """Mean attempted (blue) and successful (orange) transmissions per step, one panel per method."""
    order = method_order(series["method"])
    with matplotlib.rc_context(STYLE):
        fig = _figure(figsize=(6.0, 1.35 * len(order) + 0.6))
        axes = np.atleast_1d(fig.subplots(len(order), 1, sharex=True, sharey=True))
        for ax, method in zip(axes, order):
            s = series[series["method"] == method]
            ax.plot(s["step"], s["attempted"], color=ATTEMPTED_COLOUR, linewidth=1.5, label="Attempted")
            ax.plot(s["step"], s["successful"], color=SUCCESSFUL_COLOUR, linewidth=1.5, label="Successful")
            ax.set_title(DISPLAY_NAMES.get(method, method), loc="left", fontsize="medium")
        top = max(series["attempted"].max(), series["successful"].max(), 1.0)
        axes[0].set_ylim(-0.04 * top, 1.08 * top)  # shared; lines at 0 (Never) stay visible
        axes[-1].set_xlabel("Planning step (one robot's turn)")
        axes[-1].set_xlim(series["step"].min(), series["step"].max())
        fig.supylabel("Mean transmissions per step")
        fig.legend(*axes[0].get_legend_handles_labels(), loc="outside upper center", ncols=2, frameon=False)
        return _save(fig, stem)


def rmse_boxes(cells: pd.DataFrame, stem) -> tuple[Path, Path]:
    """Final RMSE per method, no-handshake cells (paper Fig. rmse-utility)."""
    base = cells[~cells["handshake"].astype(bool)]
    with matplotlib.rc_context(STYLE):
        fig = _figure(figsize=(6.0, 3.6))
        ax = fig.subplots()
        _box_strip(ax, base, "rmse", method_order(base["method"]))
        ax.set_ylabel("Final quantile RMSE")
        return _save(fig, stem)


def example_paths(field, paths_by_method: dict, stem, title: str) -> tuple[Path, Path]:
    """Robot paths over the field image, one panel per method (paper Fig. rasters).

    ``field`` needs ``image`` (H, W) with NaN invalid, ``extent_m`` (width, height)
    and ``grid_cells`` G; ``paths_by_method[m]`` is a list over robots of (B+1, 2)
    int arrays of (row, col) cells, start included. Axes are metres, y down
    (row 0 at the top).
    """
    width, height = field.extent_m
    g = field.grid_cells
    order = method_order(paths_by_method)
    cmap = matplotlib.colormaps["gray"].with_extremes(bad="#f2e6d9")
    with matplotlib.rc_context(STYLE):
        fig = _figure(figsize=(6.0, 3.9 * len(order) + 0.4))
        axes = np.atleast_1d(fig.subplots(len(order), 1))
        for ax, method in zip(axes, order):
            image = ax.imshow(field.image, extent=(0, width, height, 0), origin="upper",
                              cmap=cmap, interpolation="nearest")
            for k, path in enumerate(paths_by_method[method]):
                path = np.asarray(path)
                x = (path[:, 1] + 0.5) * width / g
                y = (path[:, 0] + 0.5) * height / g
                colour = ROBOT_COLOURS[k % len(ROBOT_COLOURS)]
                ax.plot(x, y, color=colour, linewidth=2.0, label=f"Robot {k + 1}")
                ax.plot(x[0], y[0], "o", color=colour, markersize=8, markeredgecolor="black")
                ax.plot(x[-1], y[-1], "^", color=colour, markersize=9, markeredgecolor="black")
            ax.set_title(DISPLAY_NAMES.get(method, method))
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
            ax.grid(False)
        fig.colorbar(image, ax=axes, label="400 nm intensity (normalised)", shrink=0.8)
        markers = [
            Line2D([], [], marker="o", linestyle="", color="0.6", markeredgecolor="black", label="Start"),
            Line2D([], [], marker="^", linestyle="", color="0.6", markeredgecolor="black", label="End"),
        ]
        handles = axes[0].get_legend_handles_labels()[0] + markers
        fig.legend(handles=handles, loc="outside lower center", ncols=6, frameon=False,
                   columnspacing=1.0, handletextpad=0.4)
        fig.suptitle(title)
        return _save(fig, stem)


DODGE = 0.06  # the handshake figure's horizontal offset between methods' columns


def handshake(cells: pd.DataFrame, stats: dict, stem) -> tuple[Path, Path]:
    """Final RMSE without vs with oracle handshake, paired per cell (paper Fig. handshake).

    ``stats`` is ``analysis.handshake_wilcoxon`` output; the bar shows "*" when its
    headline p <= 0.05, else "n.s.", and is annotated with that T and p and the number of
    pairs that are exact ties. Each method's points sit in a column of their own (``DODGE``
    apart), so equal RMSEs of different methods do not hide one another.
    """
    pairs = handshake_pairs(cells)
    headline = stats[stats["headline"]]
    order = method_order(pairs["method"])
    with matplotlib.rc_context(STYLE):
        fig = _figure(figsize=(6.0, 4.2))
        ax = fig.subplots()
        data = [pairs["rmse_no_handshake"].to_numpy(), pairs["rmse_handshake"].to_numpy()]
        ax.boxplot(data, positions=[0, 1], widths=0.35, showfliers=False,
                   medianprops={"color": "black"}, boxprops={"color": "0.3"})
        for k, method in enumerate(order):
            p = pairs[pairs["method"] == method]
            x0, x1 = 0.2 + DODGE * k, 0.8 - DODGE * (len(order) - 1 - k)
            for y0, y1 in zip(p["rmse_no_handshake"], p["rmse_handshake"]):
                ax.plot([x0, x1], [y0, y1], color=_colour(method), alpha=0.55, linewidth=0.9)
            ax.scatter(np.full(len(p), x0), p["rmse_no_handshake"], s=10, color=_colour(method), zorder=3)
            ax.scatter(np.full(len(p), x1), p["rmse_handshake"], s=10, color=_colour(method), zorder=3,
                       label=DISPLAY_NAMES.get(method, method))
        top = max(pairs["rmse_no_handshake"].max(), pairs["rmse_handshake"].max())
        span = top - min(pairs["rmse_no_handshake"].min(), pairs["rmse_handshake"].min())
        bar = top + 0.08 * span
        ax.plot([0, 0, 1, 1], [bar - 0.02 * span, bar, bar, bar - 0.02 * span], color="black", linewidth=1)
        mark = "*" if stats["significant_at_0.05"] else "n.s."
        ax.text(0.5, bar + 0.01 * span, mark, ha="center", va="bottom", fontsize="large")
        ax.set_ylim(top=bar + 0.25 * span)
        ax.text(0.5, 0.97, f"One-sided Wilcoxon ({stats['headline']}): T = {format_number(headline['T'])}, "
                f"p = {format_number(headline['p'], '.3g')}, n = {stats['n_pairs']}\n"
                f"{stats['n_zero_differences']} of {stats['n_pairs']} pairs are exact ties",
                transform=ax.transAxes, ha="center", va="top", fontsize="small")
        ax.set_xticks([0, 1], ["No handshake", "Oracle handshake"])
        ax.set_xlim(-0.5, 1.5)
        ax.set_ylabel("Final quantile RMSE")
        fig.legend(loc="outside right center", frameon=False)
        return _save(fig, stem)


def threshold_histogram(utilities: dict, thresholds: dict, stem) -> tuple[Path, Path]:
    """Histograms (log x) of finite positive expected utilities with the calibrated threshold.

    ``utilities[name]`` is a 1D array of observed expected utilities U (non-finite
    and non-positive values are not drawn; their count is noted), ``thresholds[name]``
    the threshold T for that utility; one panel per name in method order.
    """
    order = method_order(utilities)
    values = {m: np.asarray(utilities[m], dtype=float) for m in order}
    shown = {m: v[np.isfinite(v) & (v > 0)] for m, v in values.items()}
    pooled = np.concatenate([*shown.values(), [thresholds[m] for m in order]])
    bins = np.logspace(np.log10(pooled.min()), np.log10(pooled.max()), 40)
    with matplotlib.rc_context(STYLE):
        fig = _figure(figsize=(6.0, 2.2 * len(order) + 0.4))
        axes = np.atleast_1d(fig.subplots(len(order), 1, sharex=True))
        for ax, method in zip(axes, order):
            ax.hist(shown[method], bins=bins, color=_colour(method), alpha=0.8)
            ax.axvline(thresholds[method], color="black", linestyle="--", linewidth=1.2,
                       label=f"T = {thresholds[method]:.2e}")
            hidden = len(values[method]) - len(shown[method])
            ax.set_title(f"{DISPLAY_NAMES.get(method, method)} (n = {len(shown[method])}, "
                         f"{hidden} infinite or non-positive not shown)", loc="left", fontsize="medium")
            ax.set_xscale("log")
            ax.set_ylabel("Count")
            ax.legend(loc="upper right")
        axes[-1].set_xlabel("Expected message utility U")
        return _save(fig, stem)


FRONTIER_LABELS = {  # RMSE reading (stats.frontier.ERROR_COLUMNS) -> its axis label, two lines to fit a panel
    "median": "Median of paired RMSE changes\nvs Always (%)",
    "mean": "Change of the mean RMSE\nvs Always (%)",
    "field_median": "Median of paired field-RMSE changes\nvs Always (%, added reading)",
    "field_mean": "Change of the mean field RMSE\nvs Always (%, added reading)",
}


# Users' methods on the frontier: the colour-blind palette's colours that no paper method
# and no control uses and markers that no other curve uses, solid (the controls are dashed).
USER_COLOURS = ("#ca9161", "#fbafe4", "#ece133")
USER_MARKERS = ("*", "h", "<", ">", "p", "8")
# Every other curve's marker: each paper method and each control its own.
FRONTIER_MARKERS = {"action": "o", "reward": "^", "ego_reward": "v", "always": "s", "never": "D",
                    "distance": "X", "random": "P"}


def frontier_style(method: str, swept: bool, users: list[str]) -> dict:
    """{color, marker, ls} of a method's frontier curve: the paper's methods in their
    colours, the controls in theirs and dashed, each with a marker of its own
    (FRONTIER_MARKERS), and users' methods (``users``, in legend order) each a colour of
    USER_COLOURS and a marker of USER_MARKERS, solid. ``swept``: whether it has a curve
    (the unswept Always and Never are points)."""
    if method in users:
        i = users.index(method)
        return {"color": USER_COLOURS[i % len(USER_COLOURS)], "marker": USER_MARKERS[i % len(USER_MARKERS)], "ls": "-"}
    return {"color": _colour(method), "marker": FRONTIER_MARKERS.get(method, "o" if swept else "s"),
            "ls": "--" if method in CONTROL_COLOURS else "-"}


def frontier(table: pd.DataFrame, stem, title: str | None = None) -> tuple[Path, Path]:
    """Attempted load (x) against the RMSE change vs Always (y), one panel per RMSE reading the
    table holds (the paper's quantile RMSE in the first row, the added field RMSE in the
    second): one line per swept method through its percentiles with 95% CI bars on both axes,
    Always and Never as points (``frontier_style``); ``title`` above the panels."""
    users = [m for m in method_order(table["method"]) if m not in METHOD_COLOURS and m not in CONTROL_COLOURS]
    panels = {reading: columns for reading, columns in ERROR_COLUMNS.items() if set(columns) <= set(table.columns)}
    n_rows = -(-len(panels) // 2)
    with matplotlib.rc_context(STYLE):
        fig = _figure(figsize=(11.0, 4.4 * n_rows))
        for ax, (reading, (column, low, high)) in zip(np.ravel(fig.subplots(n_rows, 2)), panels.items()):
            for method in method_order(table["method"]):
                rows = table[table["method"] == method].sort_values("attempted_mean")
                x, y = rows["attempted_mean"], rows[column]
                xerr = [x - rows["attempted_ci_low"], rows["attempted_ci_high"] - x]
                yerr = [y - rows[low], rows[high] - y]
                swept = rows["percentile"].notna().any()
                style = frontier_style(method, swept, users)
                ax.errorbar(x, y, xerr=xerr, yerr=yerr, **style, ms=4 if swept else 7, lw=1.5 if swept else 0,
                            elinewidth=0.8, capsize=2, label=DISPLAY_NAMES.get(method, method))
                if swept:
                    ax.fill_between(x, rows[low], rows[high], color=style["color"], alpha=0.15, lw=0)
            ax.axhline(0, color="0.3", lw=0.8)
            ax.set_xlabel("Attempted transmissions per mission (network load)")
            ax.set_ylabel(FRONTIER_LABELS[reading])
        ax.legend(frameon=True, fontsize="small")
        if title:
            fig.suptitle(title)
        return _save(fig, stem)


def _parse_rulegraph(dot_text: str) -> tuple[dict[str, str], list[tuple[str, str]]]:
    """({node id: rule name}, [(from id, to id)]) from ``snakemake --rulegraph`` DOT text."""
    labels = dict(re.findall(r'^\s*(\d+)\s*\[\s*label\s*=\s*"([^"]+)"', dot_text, flags=re.M))
    edges = re.findall(r"^\s*(\d+)\s*->\s*(\d+)", dot_text, flags=re.M)
    return labels, edges


def rulegraph(dot_text: str, stem) -> tuple[Path, Path]:
    """The pipeline's rule graph, drawn in layers (a rule sits one layer below its deepest input)."""
    labels, edges = _parse_rulegraph(dot_text)
    parents = {node: [a for a, b in edges if b == node] for node in labels}
    depth: dict[str, int] = {}

    def layer(node: str) -> int:
        if node not in depth:
            depth[node] = 1 + max((layer(p) for p in parents[node]), default=-1)
        return depth[node]

    layers: dict[int, list[str]] = {}
    for node in sorted(labels, key=lambda n: labels[n]):
        layers.setdefault(layer(node), []).append(node)
    position = {
        node: (i - (len(nodes) - 1) / 2, -level) for level, nodes in layers.items() for i, node in enumerate(nodes)
    }
    width = max(len(nodes) for nodes in layers.values())
    with matplotlib.rc_context(STYLE):
        fig = _figure(figsize=(max(6.0, 2.1 * width), 1.0 * len(layers) + 1.0))
        ax = fig.subplots()
        for a, b in edges:
            ax.annotate("", xy=position[b], xytext=position[a],
                        arrowprops={"arrowstyle": "->", "color": "0.45", "shrinkA": 11, "shrinkB": 11})
        for node, (x, y) in position.items():
            ax.text(x, y, labels[node], ha="center", va="center", fontsize="small",
                    bbox={"boxstyle": "round", "facecolor": "#dbe9f6", "edgecolor": "#2b6ca3"})
        ax.set_xlim(-width / 2 - 0.2, width / 2 + 0.2)
        ax.set_ylim(-len(layers) + 0.5, 0.5)
        ax.set_axis_off()
        return _save(fig, stem)
