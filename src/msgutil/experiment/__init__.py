"""The experiment around the simulator: calibration (pilot survey, GP fit, thresholds),
the cell grid and its batches, and the cell files."""
