"""The public Python API (docs/api.md): its first example runs as written."""

import re
from pathlib import Path

import pandas as pd
import pytest

import msgutil

ROOT = Path(__file__).resolve().parents[1]


def examples() -> list[str]:
    return re.findall(r"```python\n(.*?)```", (ROOT / "docs/api.md").read_text(), flags=re.S)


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
    block = re.findall(r"```python\n(.*?)```", (ROOT / "docs/extending.md").read_text(), flags=re.S)[0]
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
