"""The package's layers and the workflow's entry points.

- every import between msgutil's modules runs downward, by the table ``ALLOWED``;
- no module is over 450 lines;
- the top-level Snakefile plans the default replication with workflow/profiles/default;
- the workflow runs as a Snakemake module from a directory that holds only a config.
"""

from __future__ import annotations

import ast
import importlib
import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "src" / "msgutil"
MAX_LINES = 450

# The layers, lowest first: a module may import its own layer and every layer below it.
# "base" is the top-level config, files, jobs, method_names, numerics and scheduler_hooks; "top" is cli and the package __init__.
LAYERS = ["base", "data", "sim", "experiment", "stats", "reports", "stages", "bench", "top"]
ALLOWED = {layer: set(LAYERS[: i + 1]) for i, layer in enumerate(LAYERS)}
BASE_MODULES = {"config", "files", "jobs", "method_names", "numerics", "scheduler_hooks"}


def layer_of(module: str) -> str:
    """The layer of a dotted module name under msgutil ('msgutil.sim.gp' -> 'sim')."""
    parts = module.split(".")[1:]
    if not parts or parts[0] in ("cli", "__init__"):
        return "top"
    if parts[0] in BASE_MODULES:
        return "base"
    if parts[0] in LAYERS:
        return parts[0]
    raise AssertionError(f"{module}: not in any layer; add its package to LAYERS")


def module_name(path: Path) -> str:
    rel = path.relative_to(PACKAGE.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1] if len(parts) > 1 else parts
    return ".".join(parts)


def msgutil_imports(tree: ast.AST, module: str) -> set[str]:
    """Every msgutil module that ``module`` imports (at any depth, lazy imports included)."""
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.split(".")[0] == "msgutil"}
        elif isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "msgutil":
            for alias in node.names:
                candidate = f"{node.module}.{alias.name}"
                is_module = (PACKAGE.parent / Path(*candidate.split("."))).with_suffix(".py").exists() or (
                    PACKAGE.parent / Path(*candidate.split("."))
                ).is_dir()
                out.add(candidate if is_module else node.module)
    return {name for name in out if name != "msgutil" or module.count(".") == 0} - {module}


SOURCES = sorted(PACKAGE.rglob("*.py"))


def test_every_import_runs_downward_through_the_layers():
    upward = []
    for path in SOURCES:
        module = module_name(path)
        mine = layer_of(module)
        for imported in msgutil_imports(ast.parse(path.read_text()), module):
            if imported == "msgutil":  # `from msgutil import __version__`
                continue
            theirs = layer_of(imported)
            if theirs not in ALLOWED[mine]:
                upward.append(f"{module} ({mine}) imports {imported} ({theirs})")
    assert not upward, "imports that run upward:\n" + "\n".join(upward)


def test_sim_imports_nothing_above_it():
    """The simulator stands alone: msgutil/sim/ imports none of stats, reports, stages, bench."""
    for path in sorted((PACKAGE / "sim").glob("*.py")):
        module = module_name(path)
        for imported in msgutil_imports(ast.parse(path.read_text()), module):
            assert layer_of(imported) not in {"stats", "reports", "stages", "bench"}, f"{module} imports {imported}"


def test_the_layer_table_itself():
    assert "stats" not in ALLOWED["sim"] and "sim" in ALLOWED["stats"]
    assert layer_of("msgutil.sim.gp") == "sim" and layer_of("msgutil.config") == "base"
    assert layer_of("msgutil.cli") == "top"


def test_no_module_is_over_450_lines():
    long = {str(p.relative_to(ROOT)): n for p in SOURCES if (n := len(p.read_text().splitlines())) > MAX_LINES}
    assert not long, f"modules over {MAX_LINES} lines: {long}"


@pytest.mark.parametrize("name", ["sim", "data", "experiment", "stats", "reports", "stages", "bench"])
def test_subpackages_import(name):
    importlib.import_module(f"msgutil.{name}")


def _snakemake(cwd: Path, *args: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "OPENBLAS_NUM_THREADS": "1"}
    result = subprocess.run(["snakemake", *args], cwd=cwd, capture_output=True, text=True, env=env)
    assert result.returncode == 0, f"snakemake {' '.join(args)} failed:\n{result.stdout[-3000:]}\n{result.stderr[-3000:]}"
    return result


@pytest.mark.pipeline
def test_top_level_snakefile_plans_the_default_with_the_workflow_profile(tmp_path):
    """From a copy of the repository's top level (links), `snakemake -n` starts from the
    top-level Snakefile, finds workflow/profiles/default (through profiles/) and plans
    the default replication with the profile's default resources."""
    for name in ("Snakefile", "profiles", "workflow", "config", "paper", "data"):
        (tmp_path / name).symlink_to(ROOT / name)
    result = _snakemake(tmp_path, "-n")
    out = result.stdout + result.stderr
    assert "Using workflow specific profile profiles/default" in out
    assert "rule replication_report:" in out and "rule simulate_replication_0:" in out
    simulate = out[out.index("rule simulate_replication_0:"):]
    resources = next(line for line in simulate.splitlines() if line.strip().startswith("resources:"))
    assert "mem_mb=500," in resources  # default-resources of workflow/profiles/default


MODULE_SNAKEFILE = """\
from msgutil.scheduler_hooks import (
    cancel_scheduler_timers,
    handle_sigterm_off_main_thread,
)


configfile: "config/config.yaml"


module msgutil_workflow:
    snakefile:
        "{snakefile}"
    config:
        config


use rule * from msgutil_workflow


# Snakemake runs only the main Snakefile's hooks: the workflow's, repeated
onstart:
    handle_sigterm_off_main_thread(workflow.scheduler)


onsuccess:
    cancel_scheduler_timers()


onerror:
    cancel_scheduler_timers()
"""


@pytest.mark.pipeline
@pytest.mark.slow
def test_workflow_deploys_as_a_module(tmp_path):
    """Only a config and a Snakefile with the module in a directory elsewhere: the default
    and study targets plan, and the files the workflow ships are read from the workflow."""
    (tmp_path / "config").mkdir()
    shutil.copy(ROOT / "config" / "config.yaml", tmp_path / "config" / "config.yaml")
    (tmp_path / "Snakefile").write_text(MODULE_SNAKEFILE.format(snakefile=ROOT / "workflow" / "Snakefile"))
    default = _snakemake(tmp_path, "-n", "-p")
    assert "rule replication_report:" in default.stdout
    study = _snakemake(tmp_path, "-n", "study")
    shipped = os.path.relpath(ROOT, tmp_path)
    assert f"{shipped}/paper/reported.yaml" in study.stdout
    assert f"{shipped}/data/jasper_ridge/jasperRidge2_R198.img" in study.stdout
    assert "rule study_summary:" in study.stdout
    assert not (tmp_path / "results").exists()  # a dry run writes nothing


def test_usage_doc_shows_the_module_snippet():
    text = (ROOT / "docs" / "usage.md").read_text()
    shown = MODULE_SNAKEFILE.format(snakefile="/path/to/msgutil/workflow/Snakefile")
    assert f"```python\n{shown}```" in text
