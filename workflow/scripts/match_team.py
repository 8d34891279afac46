"""rule match_team: the candidate (scene x GP length scale) whose Always and Never rows are nearest the paper's."""

from msgutil.stages import cells
from msgutil.jobs import job

with job(snakemake.log[0], snakemake.threads):
    cells.match_team(snakemake.params.grid, snakemake.input.cells, snakemake.input.gp, snakemake.params.team,
                     snakemake.output[0])
