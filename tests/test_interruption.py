"""Interrupted and re-ordered Snakemake runs give the same bytes as one uninterrupted run.

config/small.yaml, each run in its own directory with output.dir in tmp_path, its cells
in batched jobs of ``BATCH`` cells (``compute.cells_per_batch``) or in single-cell jobs.
Extra ``--config`` overrides for every run come from the environment, e.g.
``MSGUTIL_TEST_CONFIG='mission={budget: 3}' pytest tests/test_interruption.py``. The
targets are the committed tables and statistics and every cell file (figures and the
report are left out to keep the runtime down).
"""

import base64
import os
import random
import shlex
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest

from msgutil import config as config_mod
from msgutil.experiment.cells import batches, cells

ROOT = Path(__file__).resolve().parents[1]
SMALL = ["--configfile", "config/config.yaml", "config/small.yaml"]
OVERRIDES = shlex.split(os.environ.get("MSGUTIL_TEST_CONFIG", ""))
COMMITTED = ["tables/comms.csv", "tables/comms.md", "tables/comms.tex", "stats/handshake_wilcoxon.json"]
SMALL_CONFIG = config_mod.load(ROOT / "config/config.yaml", ROOT / "config/small.yaml")
STEMS = [c.stem for c in cells(SMALL_CONFIG)]
CELL_FILES = [f"cells/{stem}{ext}" for stem in STEMS for ext in (".json", ".steps.csv")]
UPSTREAM = ["scene", "field", "calibration"]
KILL_AFTER_CELLS = 12  # signal the run once this many cells are done (of len(STEMS))
BATCH = 6  # simulated cells per batched job: 78 cells (42 simulated, the others derived) in 7 jobs


def most_cells_per_job(per_batch: int) -> int:
    """The most cell files one job writes (its groups of shared cells, msgutil.experiment.sharing)."""
    return max(map(len, batches(config_mod.validate(SMALL_CONFIG | {"compute": {"cells_per_batch": per_batch}}))))

pytestmark = [pytest.mark.pipeline, pytest.mark.slow]


def workdir(path: Path) -> Path:
    """A directory running the repository's workflow (Snakefile or workflow/Snakefile)."""
    path.mkdir(parents=True, exist_ok=True)
    for name in ("Snakefile", "profiles", "workflow", "config", "paper"):
        if (ROOT / name).exists():
            (path / name).symlink_to(ROOT / name)
    return path


def command(out: Path, *targets: str, cores: int = 2, flags: tuple = (), per_batch: int = BATCH) -> list[str]:
    """snakemake on the small config writing to ``out`` with ``per_batch`` cells per job;
    default targets: the committed results."""
    targets = targets or tuple(str(out / name) for name in COMMITTED)
    config = [f"output={{dir: {out}}}", f"compute={{cells_per_batch: {per_batch}}}", *OVERRIDES]
    return ["snakemake", "--cores", str(cores), *flags, *SMALL, "--config", *config, "--", *targets]


def env() -> dict:
    return {**os.environ, "OPENBLAS_NUM_THREADS": "1"}


def run(cwd: Path, args: list[str]) -> None:
    result = subprocess.run(args, cwd=cwd, capture_output=True, text=True, env=env())
    if result.returncode != 0:
        raise AssertionError(f"{' '.join(args)} failed:\n{result.stdout[-3000:]}\n{result.stderr[-3000:]}")


def contents(out: Path) -> dict[str, bytes]:
    """{relative path: bytes} of the committed results and every cell file."""
    return {name: (out / name).read_bytes() for name in COMMITTED + CELL_FILES}


def done_cells(out: Path) -> list[str]:
    return [stem for stem in STEMS if (out / f"cells/{stem}.json").exists()]


def incomplete(cwd: Path) -> set[Path]:
    """Outputs Snakemake marks incomplete (.snakemake/incomplete/<urlsafe base64 of the path>)."""
    marks = cwd / ".snakemake" / "incomplete"
    names = [p.name for p in marks.iterdir()] if marks.is_dir() else []
    return {Path(base64.urlsafe_b64decode(n + "=" * (-len(n) % 4)).decode()).resolve() for n in names}


def outside_snapshot(root: Path, out: Path, cwd: Path) -> dict[str, tuple[int, int]]:
    """{path: (mtime_ns, size)} of every file under root that is not under out or cwd/.snakemake."""
    skip = (out.resolve(), (cwd / ".snakemake").resolve())
    snap = {}
    for p in root.rglob("*"):
        if p.is_file() and not p.is_symlink() and not any(p.resolve().is_relative_to(s) for s in skip):
            st = p.stat()
            snap[str(p)] = (st.st_mtime_ns, st.st_size)
    return snap


@pytest.fixture(scope="module")
def baseline_run(tmp_path_factory) -> Path:
    """The output.dir of one uninterrupted --cores 2 run."""
    cwd = workdir(tmp_path_factory.mktemp("baseline"))
    out = cwd / "out"
    run(cwd, command(out))
    return out


@pytest.fixture(scope="module")
def baseline(baseline_run) -> dict[str, bytes]:
    return contents(baseline_run)


def seed_upstream(baseline_run: Path, out: Path) -> None:
    """Copy the baseline's scene, field and calibration (mtimes kept) so a run starts at the cells."""
    for name in UPSTREAM:
        shutil.copytree(baseline_run / name, out / name)


@pytest.mark.parametrize("per_batch", [1, BATCH], ids=["single_cell_jobs", "batched_jobs"])
@pytest.mark.parametrize("how", ["sigterm", "sigkill_group"])
def test_interrupted_run_resumes_to_identical_results(tmp_path, baseline_run, baseline, how, per_batch):
    cwd = workdir(tmp_path / "work")
    out = tmp_path / "out"
    seed_upstream(baseline_run, out)
    sentinel = tmp_path / "outside.txt"
    sentinel.write_text("must survive")
    before_outside = outside_snapshot(tmp_path, out, cwd)
    # at most two jobs run at once and a job's cells stay marked incomplete until Snakemake
    # has registered it finished, so up to two jobs' written cells may not count yet
    in_flight = 2 * most_cells_per_job(per_batch)
    kill_after = max(KILL_AFTER_CELLS, in_flight + 2)
    proc = subprocess.Popen(command(out, per_batch=per_batch), cwd=cwd, env=env(), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.monotonic() + 600
        while len(done_cells(out)) < kill_after and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.2)
        assert proc.poll() is None, "the run ended before it could be interrupted"
        if how == "sigterm":
            proc.send_signal(signal.SIGTERM)
        else:
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    assert len(done_cells(out)) < len(STEMS), "interrupted before every cell was done"
    for p in out.rglob("*.json"):  # every file under a final name is whole
        if p.is_relative_to(out / "cells"):
            assert p.read_bytes() == baseline[str(p.relative_to(out))], f"{p} differs from the baseline"
    marked = incomplete(cwd)
    finished = {stem: (out / f"cells/{stem}.json").stat().st_mtime_ns for stem in done_cells(out)
                if (out / f"cells/{stem}.json").resolve() not in marked}
    assert len(finished) >= kill_after - in_flight

    run(cwd, ["snakemake", "--unlock", *SMALL, "--config", f"output={{dir: {out}}}", *OVERRIDES])
    run(cwd, command(out, flags=("--rerun-incomplete",), per_batch=per_batch))

    for stem, mtime in finished.items():
        assert (out / f"cells/{stem}.json").stat().st_mtime_ns == mtime, f"finished cell {stem} was recomputed"
    assert contents(out) == baseline
    assert not [p for p in out.rglob(".*.tmp-*")], "no temporary file may survive the rerun"
    assert sentinel.read_text() == "must survive"
    assert outside_snapshot(tmp_path, out, cwd) == before_outside, "nothing outside output.dir may change"


def test_cores_1_in_a_clone_elsewhere_matches(tmp_path, baseline):
    """A git clone at another path (committed workflow), one core, output.dir given relative."""
    if not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    sha = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True, check=True)
    clone = tmp_path / "deeper" / "clone"
    subprocess.run(["git", "clone", "--quiet", "--no-checkout", str(ROOT), str(clone)], check=True)
    subprocess.run(["git", "checkout", "--quiet", sha.stdout.strip()], cwd=clone, check=True)
    run(clone, command(Path("results/clone"), *(f"results/clone/{name}" for name in COMMITTED), cores=1))
    assert contents(clone / "results/clone") == baseline


def test_single_cell_jobs_match_the_batched_baseline(tmp_path, baseline_run, baseline):
    """Batching changes which process runs a cell, never its bytes."""
    cwd = workdir(tmp_path / "work")
    out = tmp_path / "out"
    seed_upstream(baseline_run, out)
    run(cwd, command(out, per_batch=1))
    assert contents(out) == baseline


def test_shuffled_subset_first_matches(tmp_path, baseline_run, baseline):
    """A seeded shuffle of a third of the cells is run first, in that order, then everything."""
    cwd = workdir(tmp_path / "work")
    out = tmp_path / "out"
    seed_upstream(baseline_run, out)
    subset = random.Random(12).sample(STEMS, len(STEMS) // 3)
    run(cwd, command(out, *(str(out / f"cells/{stem}.json") for stem in subset)))
    assert set(done_cells(out)) >= set(subset)
    run(cwd, command(out))
    assert contents(out) == baseline
