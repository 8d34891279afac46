"""rule rulegraph_dot: the pipeline's rule graph as DOT, the same bytes at every run."""

from msgutil.stages import outputs
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    outputs.rulegraph_dot(snakemake.params.snakefile, snakemake.output[0])
