"""A user's method that returns no utility, or raises, is refused: before any job by the
probe on a short synthetic mission (a ConfigError naming experiment.custom_methods.<name>),
and at run time naming the method, the cell or calibration mission, the step and robot."""

import textwrap
import time
from pathlib import Path

import pytest
import yaml

import msgutil
from msgutil.config import ConfigError, validate
from msgutil.sim.controls import MethodError
from msgutil.sim.utility import threshold_for
from test_pipeline import SMALL, snakemake, workdir

ROOT = Path(__file__).resolve().parents[1]
SMALL_FILES = (ROOT / "config/config.yaml", ROOT / "config/small.yaml")

# step >= LATE: the step at which the "late" methods go wrong (the probe's mission ends at step 8)
METHODS = textwrap.dedent('''\
    import math
    LATE = 10

    def negative(ctx, msg, own_before, mate):
        return -0.5

    def nan(ctx, msg, own_before, mate):
        return math.nan

    def string(ctx, msg, own_before, mate):
        return "0.5"

    def none(ctx, msg, own_before, mate):
        return None

    def flag(ctx, msg, own_before, mate):
        return True

    def raises(ctx, msg, own_before, mate):
        return {}["missing key"]

    def infinite(ctx, msg, own_before, mate):
        return math.inf

    def unbounded(ctx, msg, own_before, mate):
        return math.inf if mate.model.n == 0 else 1.0

    def late_negative(ctx, msg, own_before, mate):
        return -1.0 if msg.step >= LATE else 1.0

    def late_nan(ctx, msg, own_before, mate):
        return math.nan if msg.step >= LATE else 1.0

    def late_raises(ctx, msg, own_before, mate):
        if msg.step >= LATE:
            raise ZeroDivisionError("late division")
        return 1.0
''')


@pytest.fixture
def methods(tmp_path, monkeypatch):
    """The module ``bad_methods`` (METHODS) on sys.path."""
    (tmp_path / "bad_methods.py").write_text(METHODS)
    monkeypatch.syspath_prepend(str(tmp_path))
    return tmp_path


def load(name: str, attr: str | None = None) -> dict:
    custom = {"experiment": {"custom_methods": {name: f"bad_methods:{attr or name}"}}}
    return msgutil.load_config(*SMALL_FILES, overrides=custom)


@pytest.mark.parametrize(
    ("attr", "says"),
    [
        ("negative", "returned -0.5, a negative utility"),
        ("nan", "returned NaN, which is no utility"),
        ("string", "returned '0.5' (a str), not a number"),
        ("none", "returned None (a NoneType), not a number"),
        ("flag", "returned True (a bool), not a number"),
        ("raises", "raised KeyError: 'missing key'"),
    ],
)
def test_a_bad_method_is_a_config_error_naming_the_key_and_what_it_did(methods, attr, says):
    with pytest.raises(ConfigError) as caught:
        load("mine", attr)
    message = str(caught.value)
    assert message.startswith("config key experiment.custom_methods.mine: tried on a short synthetic mission")
    assert f"(bad_methods:{attr}) {says}" in message
    if attr == "raises":
        assert isinstance(caught.value.__cause__, KeyError)  # the method's own exception, kept


def test_inf_is_a_utility_and_the_probe_is_fast(methods):
    config = load("mine", "unbounded")
    assert config["experiment"]["custom_methods"] == {"mine": "bad_methods:unbounded"}
    from msgutil.sim.probe import check_methods

    start = time.perf_counter()
    check_methods(config)
    assert time.perf_counter() - start < 0.5  # three 18-call missions: tens of ms idle, room for a loaded machine


def test_a_method_that_returns_inf_for_every_message_is_refused(methods):
    with pytest.raises(ConfigError) as caught:
        load("mine", "infinite")
    assert str(caught.value) == (
        "config key experiment.custom_methods.mine (bad_methods:infinite): returned inf for every probed message "
        "(18 calls of a short synthetic mission): it always sends, so it has no threshold to calibrate "
        "(the built-in method always does just that)")


def test_validate_alone_does_not_call_the_method(methods):
    """The base layer only imports it; the probe is the simulator's (msgutil.sim.probe)."""
    assert validate({"experiment": {"custom_methods": {"mine": "bad_methods:negative"}}})


@pytest.fixture(scope="module")
def field(tmp_path_factory):
    config = msgutil.load_config(*SMALL_FILES)
    return msgutil.build_field(config, workdir=tmp_path_factory.mktemp("field"))


@pytest.mark.parametrize(
    ("attr", "says"),
    [
        ("late_negative", "returned -1.0, a negative utility"),
        ("late_nan", "returned NaN, which is no utility"),
        ("late_raises", "raised ZeroDivisionError: late division"),
    ],
)
def test_at_run_time_the_error_names_the_cell_step_robot_and_method(methods, field, attr, says):
    config = load("mine", attr)  # passes the probe: it goes wrong only from step LATE
    with pytest.raises(MethodError) as caught:
        msgutil.run_one_mission(config, field, "mine", seed=1, quantile_set="quartiles", threshold=0.5)
    message = str(caught.value)
    assert message.startswith("cell quartiles/mine/no_handshake/seed1: method mine, ")
    assert f", step 10 (robot 1): experiment.custom_methods.mine (bad_methods:{attr}) {says}" in message
    if attr == "late_raises":
        assert isinstance(caught.value.__cause__, ZeroDivisionError)
        assert str(caught.value.__cause__) == "late division"


def test_in_calibration_the_error_names_the_calibration_mission_and_the_method(methods, field):
    from msgutil.experiment.calibration import calibration_utilities
    from msgutil.experiment.cells import hyper_from_config
    from msgutil.sim.mission import MissionSpec

    config = load("mine", "late_nan")
    custom = config["experiment"]["custom_methods"]
    with pytest.raises(MethodError) as caught:
        calibration_utilities(field, hyper_from_config(config), MissionSpec.from_config(config),
                              {"extrema": [0.9, 0.95, 0.99]}, [100], controls=["mine"], custom_methods=custom)
    message = str(caught.value)
    assert message.startswith("calibration mission (Always, quantile set extrema, calibration seed 100): method always")
    assert "step 10 (robot 1): experiment.custom_methods.mine (bad_methods:late_nan) returned NaN" in message


def test_a_users_method_without_its_threshold_says_which_threshold_is_missing():
    with pytest.raises(ValueError, match="method 'novelty' needs the 'novelty' threshold; none was given"):
        threshold_for("novelty", {"reward": 1.0, "ego_reward": 1.0}, custom=("novelty",))
    with pytest.raises(ValueError, match="unknown utility 'novelty'"):  # not named in config: maybe a typo
        threshold_for("novelty", {"reward": 1.0, "ego_reward": 1.0})
    assert threshold_for("novelty", {"novelty": 0.25}, custom=("novelty",)) == 0.25


def test_run_one_mission_without_the_threshold_of_a_users_method_names_it(methods, field):
    config = load("mine", "unbounded")
    with pytest.raises(ValueError, match="method 'mine' needs the 'mine' threshold; none was given"):
        msgutil.run_one_mission(config, field, "mine", seed=0)


def test_a_slow_import_is_reported(tmp_path, monkeypatch):
    (tmp_path / "slow_module.py").write_text("import time\ntime.sleep(1.2)\n\ndef u(ctx, msg, own, mate):\n    return 1.0\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    with pytest.warns(UserWarning, match=r"experiment.custom_methods.slow: importing 'slow_module:u' took 1\.\d s"):
        validate({"experiment": {"custom_methods": {"slow": "slow_module:u"}}})


@pytest.mark.pipeline
def test_a_bad_method_stops_the_workflow_before_any_job(tmp_path, monkeypatch):
    cwd = workdir(tmp_path)
    monkeypatch.setenv("PYTHONPATH", str(cwd))
    (cwd / "bad_methods.py").write_text(METHODS)
    (cwd / "bad.yaml").write_text(yaml.safe_dump({"experiment": {"custom_methods": {"mine": "bad_methods:negative"}}}))
    result = snakemake(cwd, "--cores", "1", *SMALL, "bad.yaml", check=False)
    assert result.returncode != 0
    out = result.stdout + result.stderr
    assert "invalid configuration: config key experiment.custom_methods.mine: tried on a short synthetic mission" in out
    assert "(bad_methods:negative) returned -0.5, a negative utility" in out
    assert not (cwd / "results").exists()
