"""Every figure writes a non-empty PDF and PNG, reproducibly, and depends on its data."""

import types
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from msgutil.stats import analysis, frontier
from msgutil.reports import plots

METHODS = ["action", "always", "ego_reward", "never", "reward"]
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def frames():
    """Small cells and steps frames: 2 sets x 3 seeds, 8 steps, both handshake arms."""
    rng = np.random.default_rng(0)
    cells, steps = [], []
    for qs in ("quartiles", "extrema"):
        for seed in range(3):
            for method in METHODS:
                for hs in ([False] if method == "never" else [False, True]):
                    sent = np.ones(8, bool) if method == "always" else rng.random(8) < 0.5
                    sent &= method != "never"
                    succ = np.where(sent, rng.integers(0, 4, 8), 0)
                    rmse = 0.05 if method == "always" else float(rng.uniform(0.03, 0.08))
                    cells.append(dict(method=method, quantile_set=qs, seed=seed, handshake=hs, threshold=1e-4,
                                      attempted=int(3 * sent.sum()), successful=int(succ.sum()), rmse=rmse))
                    for step in range(8):
                        steps.append(dict(method=method, quantile_set=qs, seed=seed, handshake=hs, step=step,
                                          robot=step % 4, row=0, col=0, utility=1e-4, sent=bool(sent[step]),
                                          attempted=3 * int(sent[step]), successful=int(succ[step])))
    return pd.DataFrame(cells), pd.DataFrame(steps)


def _field():
    y, x = np.mgrid[0:30, 0:40]
    image = np.exp(-((x - 15) ** 2 + (y - 12) ** 2) / 60.0)
    image[:3, :5] = np.nan
    return types.SimpleNamespace(image=image, extent_m=(80.0, 60.0), grid_cells=10)


def _paths():
    return {m: [np.array([[1, 1], [1, 2], [2, 2]]) + k for k in range(4)] for m in ("reward", "action")}


def _calls(cells, steps):
    series = analysis.step_series(steps)
    stats = analysis.handshake_wilcoxon(cells)
    rng = np.random.default_rng(1)
    utilities = {"reward": np.r_[rng.lognormal(-8, 1, 200), np.inf, 0.0],
                 "ego_reward": rng.lognormal(-9, 1, 200)}
    return {
        "tradeoff": lambda stem: plots.tradeoff(cells, stem),
        "cumulative_load": lambda stem: plots.cumulative_load(series, stem),
        "transmissions_over_time": lambda stem: plots.transmissions_over_time(series, stem),
        "rmse_boxes": lambda stem: plots.rmse_boxes(cells, stem),
        "example_paths": lambda stem: plots.example_paths(_field(), _paths(), stem, "Example paths"),
        "handshake": lambda stem: plots.handshake(cells, stats, stem),
        "threshold_histogram": lambda stem: plots.threshold_histogram(
            utilities, {"reward": 2.8e-4, "ego_reward": 8.3e-5}, stem),
    }


@pytest.mark.parametrize("name", [
    "tradeoff", "cumulative_load", "transmissions_over_time", "rmse_boxes", "example_paths", "handshake",
    "threshold_histogram"])
def test_figure_written_and_reproducible(frames, tmp_path, name):
    call = _calls(*frames)[name]
    pdf, png = call(tmp_path / "one" / name)
    pdf2, png2 = call(tmp_path / "two" / name)
    assert (pdf.suffix, png.suffix) == (".pdf", ".png")
    assert pdf.read_bytes().startswith(b"%PDF") and png.read_bytes().startswith(PNG_MAGIC)
    assert pdf.stat().st_size > 1000 and png.stat().st_size > 1000
    assert png.read_bytes() == png2.read_bytes()
    assert pdf.read_bytes() == pdf2.read_bytes()
    assert b"CreationDate" not in pdf.read_bytes()


def test_figures_depend_on_data(frames, tmp_path):
    cells, steps = frames
    _, png = plots.rmse_boxes(cells, tmp_path / "a")
    _, png_changed = plots.rmse_boxes(cells.assign(rmse=cells["rmse"] * 2), tmp_path / "b")
    assert png.read_bytes() != png_changed.read_bytes()


def test_handshake_marks_significance(frames, tmp_path):
    cells, _ = frames
    stats = analysis.handshake_wilcoxon(cells)
    _, star = plots.handshake(cells, {**stats, "significant_at_0.05": True}, tmp_path / "star")
    _, ns = plots.handshake(cells, {**stats, "significant_at_0.05": False}, tmp_path / "ns")
    assert star.read_bytes() != ns.read_bytes()


COMMITTED_FRONTIERS = sorted((Path(__file__).resolve().parents[1] / "results/study").glob("*/tables/frontier.csv"))


@pytest.mark.parametrize("table", COMMITTED_FRONTIERS, ids=lambda p: p.parts[-3])
def test_the_committed_frontier_figures_are_what_the_code_draws(table, tmp_path):
    """The styles of users' methods leave the paper's and the controls' curves as they were."""
    from msgutil.stages.outputs import frontier_title  # noqa: PLC0415

    title = frontier_title(table.parts[-3], table.parents[1] / "stats/frontier_comparisons.csv")
    _, png = plots.frontier(pd.read_csv(table), tmp_path / "frontier", title)
    assert png.read_bytes() == (table.parents[1] / "figures/frontier.png").read_bytes()


def test_a_frontier_title_names_the_point_and_its_seeds():
    from msgutil.stages.outputs import frontier_title  # noqa: PLC0415

    study = Path(__file__).resolve().parents[1] / "results/study"
    assert frontier_title("gp_l40", study / "gp_l40/stats/frontier_comparisons.csv") == (
        "Load-accuracy frontier at gp_l40, 105 seeds")


def test_every_frontier_curve_has_its_own_style_and_a_users_never_a_controls():
    methods = ["action", "reward", "ego_reward", "always", "never", "distance", "random"]
    users = ["closeness", "novelty", "mine"]
    styles = {m: plots.frontier_style(m, m not in ("always", "never"), users) for m in methods + users}
    assert len({s["color"] for s in styles.values()}) == len(styles)  # a colour each
    assert len({s["marker"] for s in styles.values()}) == len(styles)  # and a marker each
    controls = [styles[m] for m in ("distance", "random")]
    assert all(s["ls"] == "--" for s in controls)
    for user in users:
        style = styles[user]
        assert style["ls"] == "-"
        assert style["color"] not in {s["color"] for m, s in styles.items() if m != user}
        assert style["marker"] not in set(plots.FRONTIER_MARKERS.values())  # the paper's methods' and controls'
    palette = set(plots.USER_COLOURS) | set(plots.METHOD_COLOURS.values()) | set(plots.CONTROL_COLOURS.values())
    assert len(palette) == 10  # the colour-blind palette's ten, each used once


def test_the_frontier_draws_a_panel_per_reading_the_table_holds(tmp_path):
    """Four readings (the field reading's two beside the paper's) give a second row of panels;
    a table with the paper's two readings only keeps one row."""
    from matplotlib.image import imread  # noqa: PLC0415

    two = pd.read_csv(COMMITTED_FRONTIERS[0])
    two = two[[c for c in two.columns if not c.startswith("field_")]]
    four = two.assign(**{f"field_{c}": two[c] for c in two.columns if c.startswith("rmse_")})
    assert set(frontier.ERROR_COLUMNS["field_mean"]) <= set(four.columns)
    heights = [imread(plots.frontier(t, tmp_path / name)[1]).shape[0] for name, t in (("two", two), ("four", four))]
    assert 1.8 < heights[1] / heights[0] < 2.2


def test_sorted_edges_orders_the_edges_and_keeps_every_other_line():
    from msgutil.stages.outputs import sorted_edges

    nodes = 'digraph g {\n\t0[label = "all"];\n\t1[label = "field"];\n\t2[label = "scene"];\n'
    ordered = sorted_edges(nodes + "\t2 -> 1\n\t10 -> 0\n\t1 -> 0\n}\n")
    assert ordered == nodes + "\t1 -> 0\n\t2 -> 1\n\t10 -> 0\n}\n"  # numeric, not text, order
    assert sorted_edges(ordered) == ordered


def test_the_rule_graph_is_the_same_bytes_at_every_run(tmp_path):
    """Snakemake writes the edges in set order, which changed between identical runs."""
    from msgutil.stages.outputs import rulegraph_dot

    root = Path(__file__).resolve().parents[1]
    for name in ("a.dot", "b.dot"):
        rulegraph_dot(root / "Snakefile", tmp_path / name)
    text = (tmp_path / "a.dot").read_text()
    assert (tmp_path / "b.dot").read_bytes() == (tmp_path / "a.dot").read_bytes()
    assert text.count(" -> ") > 10 and '[label = "simulate_replication_0"' in text
