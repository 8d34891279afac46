"""Control methods (not in the paper) and users' own methods beside the paper's utilities.

A *method* is a callable ``u(ctx, msg, own_before, mate) -> float``, the utility u^j of
message ``msg`` for one teammate ``mate`` (as every utility of ``msgutil.sim.utility``),
with two optional attributes:

- ``reads_beliefs`` (bool): whether it reads the sender's belief of the teammate's data
  M^j (``mate.model``). A method that does not say so is taken to read it (not shareable).
- ``reads_quantiles`` (bool): whether it reads the quantile set (``ctx.objective``). A
  method that does not say so is taken to read it (not shared across quantile sets;
  ``msgutil.experiment.sharing``).
- ``weighted`` (bool, default True): the expected utility is eq. 12, the mean of
  p_est(j) u^j over the teammates; False: the plain mean of u^j.

Controls (docs/interpretations.md, "Controls"):

- ``distance``: u^j = 1, so U is the mean p_est over the teammates (send when teammates
  are believed near); its threshold is calibrated as the paper's (Always runs, percentile).
- ``random_p<100 p>`` (e.g. ``random_p25`` for p = 0.25): U is one uniform draw in [0, 1)
  per (seed, step, sender) from the stream ``random_control``, unweighted, and
  T = 1 - p, so a message is sent with probability p (never at p = 0, always at p = 1).

Two settings of distance-only exist for the frontier's dense control sweep only
(``msgutil.config.frontier_roots``); each is ``distance`` with a threshold of its own:

- ``distance_q<pct>`` (e.g. ``distance_q42.5``): T at that percentile of distance's
  calibration utilities, as the frontier's percentile roots set it.
- ``distance_a<100 s>`` (e.g. ``distance_a40`` for s = 0.4): T is distance's smallest
  calibration utility, its atom: by eq. 13 U = p_success(r) = 1/2 exactly whenever every
  teammate is believed at or beyond r, and U is never below it, so T at the atom sends
  everything and any T above it sends none of the atom's messages. At U = T such a
  setting sends with probability s, one uniform draw per (seed, step, sender) from the
  stream ``atom_control`` (``send_at_atom``); above T it sends as the paper's rule does.

A user's method is named in config (``experiment.custom_methods: {short: module:attr}``);
``load_method`` imports it and gives it a lifetime of one mission: a class is instantiated
with no arguments and any other object deep-copied (``copy.deepcopy``; a function is
itself), once per ``UserMethod``, which the simulator makes once per mission. State kept
outside the object (a closure's cells, a generator, a module global) is not reset; the
probe (``msgutil.sim.probe``) refuses a method whose utilities show it. ``UserMethod``
is what the simulator calls: every u^j it returns is checked (a number, not NaN, not
negative; ``inf`` means "send"), and a bad value or an exception raises ``MethodError``
naming the method. ``source_hash`` is the hash of the code it runs, which the workflow
passes to the rules that call it, so that an edit reruns them.
"""

from __future__ import annotations

import copy
import hashlib
import importlib.util
import inspect
import math
import numbers

from msgutil.config import import_object
from msgutil.method_names import DISTANCE_ATOM_PREFIX, DISTANCE_PERCENTILE_PREFIX, RANDOM_PREFIX
from msgutil.sim.streams import stream


def distance(ctx, msg, own_before, mate) -> float:
    """Every teammate's utility is 1: U = mean p_est (eq. 12 with u^j = 1)."""
    return 1.0


distance.reads_beliefs = False
distance.reads_quantiles = False


def random_draw(ctx, msg, own_before, mate) -> float:
    """The same uniform draw in [0, 1) for every teammate of one (seed, step, sender)."""
    return float(stream(ctx.seed, "random_control", msg.step, msg.sender).random())


random_draw.reads_beliefs = False
random_draw.reads_quantiles = False
random_draw.weighted = False

CONTROLS = {"distance": distance}  # controls with a calibrated threshold; random_p<..> is by name
CONTROL_NAMES = ("distance", "random")


def random_name(p: float) -> str:
    """The method name of random sending with probability p: random_p25 for 0.25, random_p5 for 0.05."""
    return f"{RANDOM_PREFIX}{round(100 * float(p), 6):g}"


def random_probability(name: str) -> float | None:
    """p of a ``random_p<100 p>`` name, else None."""
    return _suffix_number(name, RANDOM_PREFIX, 100)


def distance_percentile(name: str) -> float | None:
    """pct of a ``distance_q<pct>`` name, else None."""
    return _suffix_number(name, DISTANCE_PERCENTILE_PREFIX, 1)


def send_at_atom(name: str) -> float | None:
    """s of a ``distance_a<100 s>`` name (the probability of sending at U = T), else None."""
    return _suffix_number(name, DISTANCE_ATOM_PREFIX, 100)


def _suffix_number(name: str, prefix: str, scale: float) -> float | None:
    """The number after ``prefix`` in ``name`` divided by ``scale``, or None if there is none."""
    if not name.startswith(prefix):
        return None
    try:
        return round(float(name[len(prefix):]) / scale, 8)
    except ValueError:
        return None


def family(name: str) -> str:
    """The curve a method's cells belong to: ``random`` for every random_p<..>, ``distance``
    for every distance_q<..> and distance_a<..>, else the name."""
    if random_probability(name) is not None:
        return "random"
    if distance_percentile(name) is not None or send_at_atom(name) is not None:
        return "distance"
    return name


class MethodError(RuntimeError):
    """A user's method raised, or returned something that is no utility; the message names
    the method (``experiment.custom_methods.<name>`` and its spec), and the mission adds the
    cell, step and robot. An exception the method raised is the ``__cause__``."""


def load_method(spec: str):
    """A fresh copy of the method a ``module:attr`` spec names: a class instantiated with no
    arguments, any other object deep-copied (a function is returned as it is). Raises
    ``MethodError`` (without the method's name; ``UserMethod`` adds it) if that fails."""
    obj = import_object(spec)
    attr = spec.partition(":")[2]
    if isinstance(obj, type):
        try:
            return obj()
        except Exception as err:
            raise MethodError(f"a class is instantiated without arguments for every mission, and {attr}() "
                              f"raised {type(err).__name__}: {err}") from err
    try:
        return copy.deepcopy(obj)
    except Exception as err:
        raise MethodError(f"an instance is copied for every mission (copy.deepcopy), and copying {attr} raised "
                          f"{type(err).__name__}: {err}; write the method as a class whose __init__ sets up "
                          "its state (docs/extending.md, \"A method's state\")") from err


class UserMethod:
    """The user's method ``spec`` named ``name`` in experiment.custom_methods, as the
    simulator calls it: the same declarations (``reads_beliefs``, ``reads_quantiles``,
    ``weighted``), and each u^j checked (``check_value``) and returned as a float."""

    def __init__(self, name: str, spec: str):
        self.name, self.spec = name, spec
        try:
            self.method = load_method(spec)
        except MethodError as err:
            raise MethodError(f"{self.label}: {err}") from err.__cause__
        self.reads_beliefs = reads_beliefs(self.method)
        self.reads_quantiles = reads_quantiles(self.method)
        self.weighted = weighted(self.method)

    @property
    def label(self) -> str:
        return f"experiment.custom_methods.{self.name} ({self.spec})"

    def __call__(self, ctx, msg, own_before, mate) -> float:
        try:
            value = self.method(ctx, msg, own_before, mate)
        except Exception as err:
            raise MethodError(f"{self.label} raised {type(err).__name__}: {err}") from err
        return check_value(value, self.label)


def check_value(value, label: str) -> float:
    """``value`` as a float if it is a utility (a real number >= 0, inf included), else
    MethodError naming ``label`` and what it returned."""
    rule = 'a utility is a float >= 0 (inf means "send")'
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise MethodError(f"{label} returned {value!r} (a {type(value).__name__}), not a number; {rule}")
    value = float(value)
    if math.isnan(value):
        raise MethodError(f"{label} returned NaN, which is no utility; {rule}")
    if value < 0:
        raise MethodError(f"{label} returned {value!r}, a negative utility; {rule}")
    return value


def source_hash(spec: str) -> str:
    """SHA-256 of the source files of a ``module:attr`` spec: its module's file and, if the
    object is defined elsewhere, that file too (edits to modules they import are not seen)."""
    module = spec.partition(":")[0]
    files = {importlib.util.find_spec(module).origin}
    obj = import_object(spec)
    try:
        files.add(inspect.getsourcefile(obj if inspect.isfunction(obj) or inspect.isclass(obj) else type(obj)))
    except TypeError:  # a built-in or C extension has no source file
        pass
    digest = hashlib.sha256()
    for path in sorted(f for f in files if f):
        with open(path, "rb") as fh:
            digest.update(fh.read())
    return digest.hexdigest()


def reads_beliefs(method) -> bool:
    """Whether a method reads teammates' beliefs M^j (undeclared: True, not shareable)."""
    return bool(getattr(method, "reads_beliefs", True))


def reads_quantiles(method) -> bool:
    """Whether a method reads the quantile set (undeclared: True, not shareable)."""
    return bool(getattr(method, "reads_quantiles", True))


def weighted(method) -> bool:
    """Whether a method's expected utility weights u^j by p_est (eq. 12)."""
    return bool(getattr(method, "weighted", True))
