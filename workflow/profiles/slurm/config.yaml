# Snakemake 9 workflow profile for a Slurm cluster (snakemake-executor-plugin-slurm,
# installed by `pip install -e ".[slurm]"`). Use it from the repository root:
#   snakemake --workflow-profile workflow/profiles/slurm
# A site sets its partition below and, where jobs are billed, its account
# (slurm_account). Results do not depend on any key here: seeds come from the
# configuration and every job pins one BLAS thread (compute.blas_threads).

# Submit every job (except local rules) with sbatch.
executor: slurm
# At most this many Slurm jobs queued or running at once.
jobs: 100
# Poll job states with squeue: the plugin's default, sacct, needs slurmdbd and
# never sees a job finish without it. squeue forgets a job MinJobAge seconds after
# it ends (Slurm's default 300 s is enough; keep it >= 300).
slurm-status-command: squeue
# At most 400 Slurm jobs for `study`, `frontier` or both (compute.job_budget in
# config/README.md; the local rules are not Slurm jobs): their cells run in larger
# batches where the budget needs it. A --config on the command line replaces this list,
# so repeat the budget there, e.g.
#   --config compute='{job_budget: 400}' study='{seeds: 50}'
# or give the other settings in a --configfile.
config:
  - "compute={job_budget: 400}"
# Rerun a failed job once (e.g. a node lost mid-job) before giving up.
retries: 1
# Wait this long for output files to appear on a shared file system.
latency-wait: 60
# Resources of every job unless set-resources says otherwise. One job is one
# core (no rule declares threads). A cell job (up to a batch of about 100 cells)
# takes 20 to 60 s on one core with a peak RSS near 250 MB, so 30 minutes and
# 2 GB leave ample room on a slow or shared node. A cell job's own limit is 30 minutes
# for each 500 simulated cells its batch may hold (the budget's batches can be larger).
default-resources:
  # The site's partition (sbatch -p); replace with yours (`sinfo -s` lists them).
  slurm_partition: "normal"
  # Uncomment where jobs are billed to an account (sbatch -A); otherwise the
  # plugin guesses one from the user's past jobs (sacct) and warns once.
  # slurm_account: "my_account"
  # Wall-time limit in minutes (sbatch --time).
  runtime: 30
  # Memory per job in MB (sbatch --mem).
  mem_mb: 2000
# Rules that need more than the defaults.
set-resources:
  # Maximum-likelihood GP fit on the pilot survey: a few restarts of L-BFGS-B.
  fit_gp:
    runtime: 60
    mem_mb: 4000
  # Always-send missions for every calibration seed and quantile set.
  calibrate:
    runtime: 120
    mem_mb: 4000
