"""Reports, each named for what it writes: replication (replication.md), study (study.md),
environments (environments.md) and plots (the figures)."""
