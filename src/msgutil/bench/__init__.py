"""``msgutil bench``: time the fast simulator against the reference (see ``command``)."""

from msgutil.bench.command import StageTimer, add_arguments, command, fit_power_law, instrumented, run_bench

__all__ = ["StageTimer", "add_arguments", "command", "fit_power_law", "instrumented", "run_bench"]
