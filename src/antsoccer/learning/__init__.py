"""The paper's learner, usable without the simulator (numpy and numba only)."""
