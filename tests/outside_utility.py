"""A user's own message utility, outside the msgutil package (docs/extending.md):
tests/test_extension.py puts this directory on PYTHONPATH and names it in config as
experiment.custom_methods: {closeness: outside_utility:closeness}."""


def closeness(ctx, msg, own_before, mate) -> float:
    """u^j = 1 / (1 + distance from the sender's cell to where it believes teammate j is)."""
    return 1.0 / (1.0 + ctx.grid.distance(msg.cell, mate.cell))


closeness.reads_beliefs = False  # it reads the teammate's believed cell only, not M^j
closeness.reads_quantiles = False  # nor the quantile set: its cells may be shared across sets


class Novelty:
    """A class method: the ego-reward of the message (what the sender learned), unweighted."""

    reads_beliefs = False
    weighted = False

    def __call__(self, ctx, msg, own_before, mate) -> float:
        return ctx.objective.value(own_before, msg.added_to(own_before), msg.rows, msg.cols)
