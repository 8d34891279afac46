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

A user's method is named in config (``experiment.custom_methods: {short: module:attr}``);
``load_method`` imports it (a class is instantiated with no arguments).
"""

from __future__ import annotations

from msgutil.config import import_object
from msgutil.sim.streams import stream

RANDOM_PREFIX = "random_p"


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
    if not name.startswith(RANDOM_PREFIX):
        return None
    try:
        return round(float(name[len(RANDOM_PREFIX):]) / 100, 8)
    except ValueError:
        return None


def family(name: str) -> str:
    """The curve a method's cells belong to: ``random`` for every random_p<..>, else the name."""
    return "random" if random_probability(name) is not None else name


def load_method(spec: str):
    """The method a ``module:attr`` spec names; a class is instantiated with no arguments."""
    obj = import_object(spec)
    return obj() if isinstance(obj, type) else obj


def reads_beliefs(method) -> bool:
    """Whether a method reads teammates' beliefs M^j (undeclared: True, not shareable)."""
    return bool(getattr(method, "reads_beliefs", True))


def reads_quantiles(method) -> bool:
    """Whether a method reads the quantile set (undeclared: True, not shareable)."""
    return bool(getattr(method, "reads_quantiles", True))


def weighted(method) -> bool:
    """Whether a method's expected utility weights u^j by p_est (eq. 12)."""
    return bool(getattr(method, "weighted", True))
