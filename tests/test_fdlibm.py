"""``antsoccer.sim.fdlibm`` against ``java.lang.StrictMath``, bit for bit.

The vectors in ``tests/data/fdlibm_vectors.txt.gz`` were written by Java 17's StrictMath
(``tools/fdlibm_vectors/FdlibmVectors.java``).  Every case is checked on both paths the
simulator uses: plain Python (the reference simulator) and numba-compiled (the engine).
"""

from __future__ import annotations

import gzip
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numba import njit

from antsoccer.sim import fdlibm

VECTORS = Path(__file__).resolve().parent / "data" / "fdlibm_vectors.txt.gz"
FUNCS = ("sin", "cos", "atan", "atan2")
ARITY = {"sin": 1, "cos": 1, "atan": 1, "atan2": 2}
MIN_CASES = 15_000  # per function; a truncated or regenerated-too-small file must fail


@pytest.fixture(scope="module")
def vectors() -> dict[str, tuple[np.ndarray, ...]]:
    """{func: (arg bits, [x bits,] result bits)}, each a uint64 array."""
    if not VECTORS.is_file():
        pytest.fail(
            f"fdlibm test vectors missing: {VECTORS} is part of the repository "
            "(regenerate with `java tools/fdlibm_vectors/FdlibmVectors.java`)"
        )
    rows: dict[str, list[list[int]]] = {f: [] for f in FUNCS}
    with gzip.open(VECTORS, "rt", encoding="ascii") as fh:
        for line in fh:
            if line.startswith("#") or not line.strip():
                continue
            name, *fields = line.split()
            assert len(fields) == ARITY[name] + 1, line
            rows[name].append([int(h, 16) for h in fields])
    out = {}
    for name, r in rows.items():
        assert len(r) >= MIN_CASES, f"only {len(r)} {name} vectors in {VECTORS}"
        arr = np.array(r, dtype=np.uint64)
        out[name] = tuple(np.ascontiguousarray(arr[:, i]) for i in range(arr.shape[1]))
    return out


def as_double(bits: np.ndarray) -> np.ndarray:
    return bits.view(np.float64)


def mismatches(args: tuple[np.ndarray, ...], got: np.ndarray, want: np.ndarray) -> list[str]:
    """Cases where ``got`` is not bit for bit ``want`` (any NaN matches any NaN)."""
    got_bits = got.view(np.uint64)
    want_d = as_double(want)
    want_nan = np.isnan(want_d)
    ok = np.where(want_nan, np.isnan(got), got_bits == want)
    bad = np.flatnonzero(~ok)
    return [
        "(" + ", ".join(f"{float(as_double(a[i]))!r}" for a in args) + ")"
        f" = {float(got[i])!r} [{int(got_bits[i]):016x}],"
        f" StrictMath: {float(want_d[i])!r} [{int(want[i]):016x}]"
        for i in bad
    ]


def report(name: str, bad: list[str], total: int) -> str:
    shown = "\n  ".join(bad[:20])
    return f"{name}: {len(bad)} of {total} cases differ from StrictMath:\n  {shown}"


def python_results(name: str, args: tuple[np.ndarray, ...]) -> np.ndarray:
    fn = getattr(fdlibm, name)
    cols = [as_double(a).tolist() for a in args]  # Python floats
    return np.array([fn(*xs) for xs in zip(*cols, strict=True)], dtype=np.float64)


@njit
def _compiled_loop(code, a, b, out):
    for i in range(a.size):
        if code == 0:
            out[i] = fdlibm.sin(a[i])
        elif code == 1:
            out[i] = fdlibm.cos(a[i])
        elif code == 2:
            out[i] = fdlibm.atan(a[i])
        else:
            out[i] = fdlibm.atan2(a[i], b[i])


def compiled_results(name: str, args: tuple[np.ndarray, ...]) -> np.ndarray:
    a = as_double(args[0])
    b = as_double(args[1]) if len(args) > 1 else a
    out = np.empty(a.size, dtype=np.float64)
    _compiled_loop(FUNCS.index(name), a, b, out)
    return out


@pytest.mark.parametrize("name", FUNCS)
def test_python_path_is_bit_exact(vectors, name):
    *args, want = vectors[name]
    got = python_results(name, tuple(args))
    bad = mismatches(tuple(args), got, want)
    assert not bad, report(name, bad, want.size)


@pytest.mark.parametrize("name", FUNCS)
def test_compiled_path_is_bit_exact(vectors, name):
    *args, want = vectors[name]
    got = compiled_results(name, tuple(args))
    bad = mismatches(tuple(args), got, want)
    assert not bad, report(name, bad, want.size)


def test_vectors_cover_the_hard_cases(vectors):
    """The file exercises what bit-exactness hinges on, not just easy arguments."""
    x = as_double(vectors["sin"][0])
    finite = np.isfinite(x)
    assert np.isnan(x).any() and np.isinf(x).any()
    assert (x.view(np.uint64) == np.uint64(1 << 63)).any()  # -0.0
    assert ((np.abs(x) < np.finfo(np.float64).tiny) & (x != 0)).any()  # subnormals
    assert (finite & (np.abs(x) > 2.0**20 * math.pi / 2)).sum() > 1000  # large reduction
    assert (finite & (np.abs(x) > 1e300)).sum() > 100
    assert (np.abs(x) <= 10).sum() > 5000  # the simulator's range
    y, xx = (as_double(a) for a in vectors["atan2"][:2])
    assert ((y == 0) & np.signbit(y) & (xx < 0)).any()  # atan2(-0, -x) = -pi
    assert ((np.abs(y) <= 3) & (np.abs(xx) <= 3)).sum() > 5000


def test_not_simply_the_c_library(vectors):
    """fdlibm is not what the C library returns: count the arguments where they differ.

    Nothing is required of the C library (the count may be zero on some platform); what is
    required is that on exactly those arguments this module returns fdlibm's result.
    """
    c_funcs = {"sin": math.sin, "cos": math.cos, "atan": math.atan, "atan2": math.atan2}

    def c_call(fn, *xs):
        try:
            return fn(*xs)
        except ValueError:  # math.sin(inf): Python raises where C returns NaN
            return math.nan

    lines = []
    for name, c_fn in c_funcs.items():
        *args, want = vectors[name]
        cols = [as_double(a).tolist() for a in args]
        c_res = np.array([c_call(c_fn, *xs) for xs in zip(*cols, strict=True)], dtype=np.float64)
        differ = np.flatnonzero(
            (c_res.view(np.uint64) != want) & ~(np.isnan(c_res) & np.isnan(as_double(want)))
        )
        sub_args = tuple(a[differ] for a in args)
        for path, results in (("python", python_results), ("compiled", compiled_results)):
            bad = mismatches(sub_args, results(name, sub_args), want[differ])
            assert not bad, report(f"{name} ({path})", bad, differ.size)
        lines.append(f"{name}: C library differs from fdlibm on {differ.size} of {want.size}")
    print("\n" + "\n".join(lines))


@settings(max_examples=300, deadline=None)
@given(st.floats(allow_nan=True, allow_infinity=True), st.floats(allow_nan=True))
def test_python_and_compiled_paths_agree(x, y):
    """Beyond the vectors: both paths give the same bits for any doubles."""
    args = (np.array([x]).view(np.uint64), np.array([y]).view(np.uint64))
    for name in FUNCS:
        a = args[: ARITY[name]]
        p = python_results(name, a)
        c = compiled_results(name, a)
        same = (p.view(np.uint64) == c.view(np.uint64)) | (np.isnan(p) & np.isnan(c))
        assert same.all(), (name, x, y, p[0], c[0])



@njit
def _compiled_sincos(a, s_out, c_out):
    for i in range(a.size):
        s_out[i], c_out[i] = fdlibm.sincos(a[i])


@pytest.mark.parametrize("name", ("sin", "cos"))
def test_sincos_is_bit_exact(vectors, name):
    """sincos shares one argument reduction; each half must be StrictMath's bits."""
    args, want = vectors[name]
    x = as_double(args)
    s_out, c_out = np.empty_like(x), np.empty_like(x)
    _compiled_sincos(x, s_out, c_out)
    got = s_out if name == "sin" else c_out
    bad = mismatches((args,), got, want)
    assert not bad, report(f"compiled sincos ({name})", bad, want.size)
    part = 0 if name == "sin" else 1
    py = np.array([fdlibm.sincos(v)[part] for v in x.tolist()])
    bad = mismatches((args,), py, want)
    assert not bad, report(f"python sincos ({name})", bad, want.size)
