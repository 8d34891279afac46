"""The functions that Snakemake scripts call. The critical-path stages (data, calibration,
cells) import no plotting except the field's quick-look, imported inside its stage;
``outputs`` holds the tables, statistics, reports and figures."""
