"""The vector-lane sincos and atan2 (antsoccer.sim.fdlibm_lanes) are the scalar fdlibm
functions, bit for bit, element by element: on StrictMath's own test vectors, on the
arguments the physics feeds them, on edge cases, and on arbitrary doubles."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from numba import njit
from test_fdlibm import as_double, mismatches, report, vectors  # noqa: F401 (fixture)

from antsoccer.config import MAX_TEAM_SIZE
from antsoccer.sim import fdlibm, fdlibm_lanes
from antsoccer.sim.physics import LANES

BLOCKS = (1, 2, 5, 7, 8, 9, 10, 16, 22)  # team sizes' lane counts, both sides of 8


@njit
def _lanes(y, x, s, c, a, block):
    """s, c = sincos_lanes(x) and a = atan2_lanes(y, x) over blocks of `block` (each
    copied to padded buffers)."""
    by = np.zeros(32)
    bx = np.zeros(32)
    bs = np.zeros(32)
    bc = np.zeros(32)
    ba = np.zeros(32)
    for start in range(0, x.size, block):
        m = min(block, x.size - start)
        for i in range(m):
            by[i] = y[start + i]
            bx[i] = x[start + i]
        fdlibm_lanes.sincos_lanes(bx, bs, bc, m)
        fdlibm_lanes.atan2_lanes(by, bx, ba, m)
        for i in range(m):
            s[start + i] = bs[i]
            c[start + i] = bc[i]
            a[start + i] = ba[i]


@njit
def _scalar_sincos(x, s, c):
    for i in range(x.size):
        s[i], c[i] = fdlibm.sincos(x[i])


@njit
def _scalar_atan2(y, x, out):
    for i in range(x.size):
        out[i] = fdlibm.atan2(y[i], x[i])


@njit
def _common_counts(y, x):
    """(elements in sincos_lanes' vector domain, pairs in atan2_lanes')."""
    a = 0
    b = 0
    for i in range(x.size):
        a += fdlibm_lanes._sincos_common(x[i])
        b += fdlibm_lanes._atan2_common(y[i], x[i])
    return a, b


def same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    """Bit for bit, except that any NaN equals any NaN."""
    eq = a.view(np.uint64) == b.view(np.uint64)
    return bool(np.all(eq | (np.isnan(a) & np.isnan(b))))


EDGES = np.array([
    0.0, -0.0, 1.0, -1.0, 1e-300, -1e-300, 5e-324, 1e-9, 2.0**-27, 2.0**-29, 0.3, 0.78125,
    np.pi / 4, np.nextafter(np.pi / 4, 9), np.pi / 2, np.pi, 1.5 * np.pi, 2 * np.pi,
    -np.pi / 2, -np.pi, 6.99999, 7.0, -7.0, 7.1, 100.0, 1e6, 1e300, np.inf, -np.inf,
    np.nan, 7 / 16, 11 / 16, 19 / 16, 39 / 16, 2.0**60, 2.0**-60,
])


def test_lanes_cover_every_team_size():
    assert 2 * MAX_TEAM_SIZE <= LANES and LANES % 8 == 0


def test_sincos_lanes_is_strictmath_on_its_vectors(vectors):  # noqa: F811
    for name in ("sin", "cos"):
        args, want = vectors[name]
        x = as_double(args)
        for block in (8, 10):
            s, c, a = np.empty_like(x), np.empty_like(x), np.empty_like(x)
            _lanes(x, x, s, c, a, block)
            bad = mismatches((args,), s if name == "sin" else c, want)
            assert not bad, report(f"sincos_lanes ({name}, blocks of {block})", bad, want.size)


def test_atan2_lanes_is_strictmath_on_its_vectors(vectors):  # noqa: F811
    y_bits, x_bits, want = vectors["atan2"]
    for block in (8, 10):
        out, s, c = np.empty(want.size), np.empty(want.size), np.empty(want.size)
        _lanes(as_double(y_bits), as_double(x_bits), s, c, out, block)
        bad = mismatches((y_bits, x_bits), out, want)
        assert not bad, report(f"atan2_lanes (blocks of {block})", bad, want.size)


def test_lanes_match_the_scalar_functions_on_physics_arguments():
    """Headings in [0, 2pi], angles in (-pi, pi], components of robot-sized vectors, and
    edge cases, in every block size; most of them take the vector pass (else the test
    would only test the fallback)."""
    rng = np.random.default_rng(20261221)
    n = 200_000
    ang = np.concatenate([rng.uniform(0, 2 * np.pi, n), rng.uniform(-np.pi, np.pi, n),
                          rng.uniform(-7.5, 7.5, n), EDGES])
    y = np.concatenate([rng.normal(0, 0.3, 2 * n), rng.normal(0, 1, n) * 10.0
                        ** rng.integers(-40, 40, n), np.repeat(EDGES, EDGES.size)])
    x = np.concatenate([rng.normal(0, 0.3, 2 * n), rng.normal(0, 1, n) * 10.0
                        ** rng.integers(-40, 40, n), np.tile(EDGES, EDGES.size)])
    s0, c0 = np.empty_like(ang), np.empty_like(ang)
    _scalar_sincos(ang, s0, c0)
    a0 = np.empty_like(x)
    _scalar_atan2(y, x, a0)
    for block in BLOCKS:
        s, c, a = np.empty_like(ang), np.empty_like(ang), np.empty_like(ang)
        _lanes(ang, ang, s, c, a, block)
        assert same_bits(s, s0) and same_bits(c, c0), block
        s, c, a = np.empty_like(x), np.empty_like(x), np.empty_like(x)
        _lanes(y, x, s, c, a, block)
        assert same_bits(a, a0), block
    common_sc, _ = _common_counts(ang, ang)
    _, common_at = _common_counts(y, x)
    assert common_sc > 0.9 * ang.size and common_at > 0.8 * x.size


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(st.floats(allow_nan=True, allow_infinity=True),
                          st.floats(allow_nan=True, allow_infinity=True)),
                min_size=1, max_size=LANES))
def test_lanes_match_the_scalar_functions_on_any_doubles(pairs):
    y = np.array([p[0] for p in pairs])
    x = np.array([p[1] for p in pairs])
    s0, c0, a0 = np.empty_like(x), np.empty_like(x), np.empty_like(x)
    _scalar_sincos(x, s0, c0)
    _scalar_atan2(y, x, a0)
    s, c, a = np.empty_like(x), np.empty_like(x), np.empty_like(x)
    _lanes(y, x, s, c, a, x.size)
    assert same_bits(s, s0) and same_bits(c, c0) and same_bits(a, a0)
