"""Kechze (stub)."""
import numpy as np
from numba import njit


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    pass


def make_memory(cfg, side: int, seed: int):
    return np.zeros(1), np.zeros(1, np.int64)
