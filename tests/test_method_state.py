"""A user's method with state (docs/extending.md, "A method's state"): its state lives for one
mission, whatever the form, or the method is refused before any job; the probe's other named
errors and its slow-method warning; load_run refuses a run whose method's code has changed."""

import copy
import re
import textwrap
import warnings

import pytest

import msgutil
from msgutil.config import ConfigError, deep_merge
from msgutil.experiment.cells import Cell, hyper_from_config, run_mission_for
from test_api import ROOT, examples

SMALL_FILES = (ROOT / "config/config.yaml", ROOT / "config/small.yaml")
T_TINY = 1e-12  # below every positive ego-reward: the bucket alone decides

# The docs' TokenBucket (mypkg/bucket.py) in the other forms a user may write it in.
FORMS = textwrap.dedent('''\
    import math

    from mypkg.bucket import TokenBucket

    instance = TokenBucket()


    def _closure():
        state = TokenBucket()

        def bucket(ctx, msg, own_before, mate):
            return state(ctx, msg, own_before, mate)

        return bucket


    closure = _closure()


    def _generator():
        state, value = TokenBucket(), None
        while True:
            value = state(*(yield value))


    _running = _generator()
    next(_running)


    def generator(ctx, msg, own_before, mate):
        return _running.send((ctx, msg, own_before, mate))


    class HoldsGenerator:
        def __init__(self):
            self.running = _generator()
            next(self.running)

        def __call__(self, *args):
            return self.running.send(args)


    holds_generator = HoldsGenerator()


    class NeedsCapacity:
        def __init__(self, capacity):
            self.capacity = capacity

        def __call__(self, ctx, msg, own_before, mate):
            return 1.0


    def slow(ctx, msg, own_before, mate):
        """The paper's Action, computed 40 times afresh: 40 times its cost, whatever the load."""
        from dataclasses import replace
        from weakref import WeakKeyDictionary

        from msgutil.sim.utility import Teammate, action

        for _ in range(40):
            value = action(ctx, replace(msg, _added=WeakKeyDictionary()), own_before, Teammate(mate.cell, mate.model))
        return value
''')
SPECS = {"class": "mypkg.bucket:TokenBucket", "instance": "mypkg.forms:instance"}


@pytest.fixture
def mypkg(tmp_path, monkeypatch):
    """mypkg.bucket (the docs' block) and mypkg.forms (FORMS) on sys.path, imported afresh."""
    import sys

    (tmp_path / "mypkg").mkdir()
    (tmp_path / "mypkg/__init__.py").write_text("")
    (tmp_path / "mypkg/bucket.py").write_text(next(b for b in examples("docs/extending.md")
                                                   if b.startswith("# mypkg/bucket.py")))
    (tmp_path / "mypkg/forms.py").write_text(FORMS)
    monkeypatch.syspath_prepend(str(tmp_path))
    for name in [m for m in sys.modules if m.split(".")[0] == "mypkg"]:  # another test's mypkg
        monkeypatch.delitem(sys.modules, name)
    yield tmp_path / "mypkg"
    for name in [m for m in sys.modules if m.split(".")[0] == "mypkg"]:  # nor this one's for the next test
        del sys.modules[name]


def load(**custom) -> dict:
    return msgutil.load_config(*SMALL_FILES, overrides={"experiment": {"custom_methods": custom}})


@pytest.fixture(scope="module")
def field(tmp_path_factory):
    return msgutil.build_field(msgutil.load_config(*SMALL_FILES), workdir=tmp_path_factory.mktemp("field"))


def cell(config, field, method, seed):
    result = run_mission_for(config, field, hyper_from_config(config), T_TINY, Cell(method, "extrema", seed, False))
    return result.summary, result.steps


def test_the_bucket_throttles_each_robot_as_the_docs_say(mypkg, field):
    """3 robots x 4 turns: each robot's turns 0, 1 and 2 are sent, turn 3 is not (no token);
    and robot i's k-th turn is step k N + i."""
    config = load(bucket=SPECS["class"])
    summary, steps = cell(config, field, "bucket", 0)
    n = config["mission"]["n_robots"]
    assert [step["step"] for step in steps] == [k * n + i for k in range(4) for i in range(n)]
    assert [step["sent"] for step in steps] == [True] * 3 * n + [False] * n
    assert summary["attempted"] == 3 * n * (n - 1)


@pytest.mark.parametrize("form", ["class", "instance"])
def test_a_class_or_an_instance_starts_every_mission_afresh(mypkg, field, form):
    """The same cells in any order, after any other missions and the probe in the same
    process: what batching, --cores, resuming or the API change. The instance itself is
    never changed (each mission gets a deep copy)."""
    from mypkg import forms

    config = load(bucket=SPECS[form])
    first = [cell(config, field, "bucket", seed) for seed in (0, 1)]
    pristine = copy.deepcopy(vars(forms.instance))
    load(bucket=SPECS[form])  # the probe again, as load_run and each batch's process do
    backwards = [cell(config, field, "bucket", seed) for seed in (1, 0)][::-1]
    again = [cell(config, field, "bucket", seed) for seed in (0, 1)]
    assert first == backwards == again
    assert vars(forms.instance) == pristine == {"tokens": {}, "turn": {}, "rated": {}}


@pytest.mark.parametrize("form", ["closure", "generator"])
def test_state_outside_the_copy_is_refused_before_any_job(mypkg, form):
    with pytest.raises(ConfigError) as caught:
        load(bucket=f"mypkg.forms:{form}")
    message = str(caught.value)
    assert message.startswith(f"config key experiment.custom_methods.bucket (mypkg.forms:{form}): replayed on the "
                              "same short synthetic mission after another one, it returned other utilities (call ")
    assert "it keeps state from one mission to the next" in message
    assert message.endswith("write it as a class that sets up its state in __init__: every mission gets a fresh "
                            "instance (docs/extending.md, \"A method's state\")")


@pytest.mark.parametrize(("attr", "reason"), [
    ("holds_generator", "an instance is copied for every mission (copy.deepcopy), and copying holds_generator raised "
     "TypeError: cannot pickle 'generator' object; write the method as a class whose __init__ sets up its state "
     "(docs/extending.md, \"A method's state\")"),
    ("NeedsCapacity", "a class is instantiated without arguments for every mission, and NeedsCapacity() raised "
     "TypeError: NeedsCapacity.__init__() missing 1 required positional argument: 'capacity'"),
])
def test_a_method_that_cannot_be_made_for_a_mission_is_refused_naming_the_key(mypkg, attr, reason):
    with pytest.raises(ConfigError) as caught:
        load(mine=f"mypkg.forms:{attr}")
    assert str(caught.value) == ("config key experiment.custom_methods.mine: tried on a short synthetic mission before "
                                 f"any job, experiment.custom_methods.mine (mypkg.forms:{attr}): {reason}")
    assert isinstance(caught.value.__cause__, TypeError)


def test_a_slow_method_is_warned_about_with_its_projected_cell_time(mypkg):
    """40 Action calls a call; a small cell calls it up to 3 x 4 x 2 = 24 times."""
    with pytest.warns(UserWarning) as caught:
        load(slow="mypkg.forms:slow")
    (warning,) = [w for w in caught if "experiment.custom_methods.slow" in str(w.message)]
    message = str(warning.message)
    found = re.fullmatch(r"config key experiment.custom_methods.slow \(mypkg.forms:slow\): (\S+) ms per call on the "
                         r"probe's mission, (\d+)x the paper's Action there \(\S+ ms; the warning is at 10x\); a cell of "
                         r"this configuration calls it up to 24 times, so its calls alone project (\S+) s per cell",
                         message)
    per_call_ms, ratio, projected = float(found[1]), int(found[2]), float(found[3])
    assert ratio >= 10
    assert projected == pytest.approx(24 * per_call_ms / 1e3, rel=0.01, abs=0.05)  # printed to 3 digits and 0.1 s


def test_a_fast_method_is_not_warned_about(mypkg):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        load(bucket=SPECS["class"])


@pytest.fixture
def finished(mypkg, field, tmp_path):
    """A run's output root as the pipeline leaves it for load_run (field, GP, thresholds
    calibrated with the bucket's source hash in the params, as the workflow passes it)."""
    from msgutil.sim.controls import source_hash
    from msgutil.stages.calibration import calibrate, fit_gp

    config = load(bucket=SPECS["class"])
    root = tmp_path / config["output"]["dir"]
    (root / "field").mkdir(parents=True)
    field.save(root / "field/field.npz")
    fit_gp(config, root / "field/field.npz", root / "calibration/gp.yaml")
    params = deep_merge(config, {"experiment": {"custom_method_sources": {"bucket": source_hash(SPECS["class"])}}})
    calibrate(params, root / "field/field.npz", root / "calibration/gp.yaml", root / "calibration/thresholds.yaml",
              root / "calibration/utilities.csv")
    return root


def test_load_run_refuses_a_method_whose_code_changed_unless_asked(mypkg, finished):
    from msgutil.experiment.runs import ChangedMethodError
    from msgutil.sim.controls import source_hash

    overrides = {"experiment": {"custom_methods": {"bucket": SPECS["class"]}}}
    then = source_hash(SPECS["class"])
    run = msgutil.load_run(finished, *SMALL_FILES, overrides=overrides)
    assert run.run_one_mission("bucket", seed=0).summary["method"] == "bucket"
    bucket = mypkg / "bucket.py"
    bucket.write_text(bucket.read_text().replace("CAPACITY, REFILL = 2.0, 0.5", "CAPACITY, REFILL = 3.0, 0.5"))
    today = source_hash(SPECS["class"])
    with pytest.raises(ChangedMethodError) as caught:
        msgutil.load_run(finished, *SMALL_FILES, overrides=overrides)
    assert str(caught.value) == (
        f"experiment.custom_methods.bucket (mypkg.bucket:TokenBucket): the run's cells were made with source SHA-256 "
        f"{then} ({finished}/calibration/thresholds.yaml, method_sources) but the importable code's is {today}, so "
        "the cells simulated now would differ from the run's; rerun the pipeline (it reruns what calls the method), "
        "restore that code, or pass current_code=True to simulate with today's code")
    assert isinstance(caught.value, ValueError) and then != today
    assert msgutil.load_run(finished, *SMALL_FILES, overrides=overrides, current_code=True).config == run.config


def test_load_run_refuses_a_run_that_recorded_no_hash(mypkg, finished):
    from msgutil.experiment.runs import ChangedMethodError
    from msgutil.files import read_yaml, write_yaml

    thresholds = finished / "calibration/thresholds.yaml"
    write_yaml({k: v for k, v in read_yaml(thresholds).items() if k != "method_sources"}, thresholds)
    overrides = {"experiment": {"custom_methods": {"bucket": SPECS["class"]}}}
    with pytest.raises(ChangedMethodError, match="made with source SHA-256 none recorded"):
        msgutil.load_run(finished, *SMALL_FILES, overrides=overrides)
    assert msgutil.load_run(finished, *SMALL_FILES)  # without the method, the hash is not needed
