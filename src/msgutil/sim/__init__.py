"""The simulator: a mission from a field and GP hyperparameters (gp, objective, planner,
network, streams, utility, mission) and ``reference``, the slow oracle of the same."""
