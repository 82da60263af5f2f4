"""antsoccer: Soccer Without Intelligence (Mericli & Akin, ROBIO 2008), fast and faithful."""

from __future__ import annotations

import hashlib
import os
import sys
import tempfile
from pathlib import Path

__version__ = "0.1.0"


def _configure_numba_cache() -> None:
    """Keep numba's compile cache in a folder keyed by a hash of this package's sources.

    numba invalidates a cached function only when its *own* file changes, not when a
    function it calls (and inlines) in another file does; a cache keyed by all sources
    can never serve stale machine code.  A user's NUMBA_CACHE_DIR is respected.
    """
    if os.environ.get("NUMBA_CACHE_DIR"):
        return
    pkg = Path(__file__).resolve().parent
    digest = hashlib.sha1()
    for path in sorted(pkg.rglob("*.py")):
        digest.update(path.relative_to(pkg).as_posix().encode())
        digest.update(path.read_bytes())
    name = f"numba-{__version__}-{digest.hexdigest()[:16]}"
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "antsoccer"
    try:
        (base / name).mkdir(parents=True, exist_ok=True)
        cache = base / name
    except OSError:
        cache = Path(tempfile.gettempdir()) / "antsoccer" / name
        cache.mkdir(parents=True, exist_ok=True)
    os.environ["NUMBA_CACHE_DIR"] = str(cache)
    if "numba" in sys.modules:  # imported before us: tell its live config too
        sys.modules["numba"].config.CACHE_DIR = str(cache)


_configure_numba_cache()


def __getattr__(name: str):
    """``from antsoccer import Team`` (as the team API's docs write it), imported lazily:
    the package itself stays quick to import."""
    if name in ("Team", "TeamView"):
        from antsoccer.teams import base

        return getattr(base, name)
    raise AttributeError(f"module 'antsoccer' has no attribute {name!r}")
