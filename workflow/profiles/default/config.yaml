# Default workflow profile. Snakemake picks it up by itself (as workflow/profiles/default
# beside workflow/Snakefile, or as profiles/default, a link to it, beside the top-level
# Snakefile); command-line flags override it (e.g. `snakemake --cores 1`),
# and `--workflow-profile none` switches it off.
cores: 2
# The cell jobs are generated rules, one per batch (simulate_<root>_<batch>, see
# workflow/rules/simulate.smk), so their memory comes from the default resources:
# one default cell peaks at about 240 MB (docs/performance.md) and a batch runs its
# cells one after another. Every other rule declares its own mem_mb.
default-resources:
  mem_mb: 500
  # Snakemake's own default disk_mb reads the inputs' sizes, which `snakemake --report`
  # cannot evaluate (it warned "coroutine ... was never awaited" once per rule); no rule
  # here needs more than this of scratch disk.
  disk_mb: 1000
