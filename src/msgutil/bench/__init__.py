"""``msgutil bench``: time the fast simulator against the reference, one module per section
of the report (``command`` runs them and writes the JSON; see its docstring)."""

from msgutil.bench.command import add_arguments, command, run_bench
from msgutil.bench.scaling import fit_power_law
from msgutil.bench.stages import StageTimer, instrumented

__all__ = ["StageTimer", "add_arguments", "command", "fit_power_law", "instrumented", "run_bench"]
