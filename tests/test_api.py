"""The public Python API (docs/api.md) and the method writer's docs (docs/extending.md): their examples run as written."""

import re
import sys
from pathlib import Path

import pandas as pd
import pytest

import msgutil

ROOT = Path(__file__).resolve().parents[1]


def examples(doc: str = "docs/api.md", language: str = "python") -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", (ROOT / doc).read_text(), flags=re.S)


def test_the_documented_example_runs(monkeypatch, tmp_path):
    monkeypatch.chdir(ROOT)
    scope: dict = {}
    exec(compile(examples()[0], "docs/api.md", "exec"), scope)
    assert scope["half"].summary["attempted"] < scope["always"].summary["attempted"]
    assert scope["always"].summary["attempted"] == (3 - 1) * 3 * 4  # small.yaml: 3 robots, budget 4


def test_collect_cells_reads_what_run_one_mission_wrote(tmp_path):
    from msgutil.experiment.cells import write_cell

    config = msgutil.load_config(ROOT / "config/config.yaml", ROOT / "config/small.yaml",
                                 overrides={"experiment": {"seeds": [0]}})
    field = msgutil.build_field(config, workdir=tmp_path)
    for method in ("always", "never"):
        result = msgutil.run_one_mission(config, field, method, seed=0, quantile_set="extrema")
        stem = tmp_path / f"run/cells/extrema/{method}/no_handshake/seed0"
        stem.parent.mkdir(parents=True)
        write_cell(result, f"{stem}.json", f"{stem}.steps.csv")
    cells = msgutil.collect_cells(tmp_path / "run")
    assert isinstance(cells, pd.DataFrame) and sorted(cells["method"]) == ["always", "never"]
    assert cells.set_index("method").loc["never", "attempted"] == 0
    with pytest.raises(FileNotFoundError):
        msgutil.collect_cells(tmp_path / "nothing")


def test_a_bad_override_names_the_key():
    from msgutil.config import ConfigError

    with pytest.raises(ConfigError, match=r"experiment\.random_probabilities"):
        msgutil.load_config(overrides={"experiment": {"random_probabilities": [2]}})


def test_the_extending_example_is_a_working_method(tmp_path, monkeypatch):
    """docs/extending.md's module, written to a package of its own, named in config and run."""
    block = examples("docs/extending.md")[0]
    (tmp_path / "mypkg").mkdir()
    (tmp_path / "mypkg/__init__.py").write_text("")
    (tmp_path / "mypkg/utils.py").write_text(block)
    monkeypatch.syspath_prepend(str(tmp_path))
    config = msgutil.load_config(ROOT / "config/config.yaml", ROOT / "config/small.yaml",
                                 overrides={"experiment": {"custom_methods": {"mine": "mypkg.utils:my_distance"}}})
    field = msgutil.build_field(config, workdir=tmp_path)
    mine = msgutil.run_one_mission(config, field, "mine", seed=0, threshold=0.8)
    distance = msgutil.run_one_mission(config, field, "distance", seed=0, threshold=0.8)
    assert mine.summary | {"method": "distance"} == distance.summary  # the worked example is distance


def test_the_method_writers_reference_examples_run():
    """docs/extending.md, "What a method may read": its blocks in order, in one scope."""
    blocks = [b for b in examples("docs/extending.md") if not b.startswith("# mypkg/")]
    assert len(blocks) >= 5  # the probe's step, the GP, the message, the teammate, the context
    scope: dict = {}
    for block in blocks:
        exec(compile(block, "docs/extending.md", "exec"), scope)
    assert scope["k"] == 2 and scope["gain"] > 0


def test_the_novelty_example_reads_the_teammate_model(tmp_path, monkeypatch):
    """docs/extending.md's second example, named in config by its YAML block: at step 0 no
    teammate holds data, so u^j is the mean |y - prior mean| of the sender's measurement."""
    import numpy as np
    import yaml

    from msgutil.experiment.cells import Cell, hyper_from_config, run_mission_for

    module = next(b for b in examples("docs/extending.md") if b.startswith("# mypkg/novelty.py"))
    (tmp_path / "mypkg").mkdir()
    (tmp_path / "mypkg/__init__.py").write_text("")
    (tmp_path / "mypkg/novelty.py").write_text(module)
    monkeypatch.syspath_prepend(str(tmp_path))
    for name in [m for m in sys.modules if m.split(".")[0] == "mypkg"]:  # another test's mypkg
        monkeypatch.delitem(sys.modules, name)
    named = yaml.safe_load(next(b for b in examples("docs/extending.md", "yaml") if "novelty" in b))
    config = msgutil.load_config(ROOT / "config/config.yaml", ROOT / "config/small.yaml", overrides=named)
    field = msgutil.build_field(config, workdir=tmp_path)
    hyper = hyper_from_config(config)
    result = run_mission_for(config, field, hyper, 0.0, Cell("novelty", "extrema", 0, False), keep_state=True)
    _, _, y = result.firsthand[0]
    first = result.steps[0]
    assert first["u_1"] == first["u_2"] == float(np.mean(np.abs(y - hyper.mean)))
    later = [step for step in result.steps if step["robot"] == 0][-1]  # teammates now hold messages
    assert later["u_1"] != float(np.mean(np.abs(result.firsthand[later["step"]][2] - hyper.mean)))
    assert result.summary["attempted"] == (3 - 1) * 3 * 4  # T = 0 sends every message
