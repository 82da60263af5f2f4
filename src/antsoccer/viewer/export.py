"""Export a recording as a PNG (one frame) or an animated GIF."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from antsoccer.errors import ConfigError
from antsoccer.recording import Recording
from antsoccer.viewer.draw import FieldPainter


def frame_range(rec: Recording, start_s: float | None, stop_s: float | None) -> tuple[int, int]:
    """Tick range [first, last] for times in seconds (None: the whole game)."""
    first = 0 if start_s is None else int(round(start_s / rec.dt))
    last = rec.n_ticks - 1 if stop_s is None else int(round(stop_s / rec.dt))
    if not 0 <= first <= last < rec.n_ticks:
        raise ConfigError(f"--from/--to must lie within 0..{(rec.n_ticks - 1) * rec.dt:g} s "
                          f"with from <= to, got {start_s}..{stop_s}")
    return first, last


def export(rec: Recording, out: str | Path, start_s=None, stop_s=None, width: int = 640,
           fps: int = 10) -> Path:
    """Write `out` (.png: the last frame of the range; .gif: the range at `fps`)."""
    out = Path(out)
    suffix = out.suffix.lower()
    if suffix not in (".png", ".gif"):
        raise ConfigError(f"--out must end in .png or .gif, got {out.name!r}")
    first, last = frame_range(rec, start_s, stop_s)
    painter = FieldPainter(rec, width=width)
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=out.name + ".", suffix=suffix, dir=out.parent)
    os.close(fd)
    try:
        if suffix == ".png":
            painter.frame(last, trail=40).save(tmp, format="PNG")
        else:
            step = max(1, int(round(1.0 / (fps * rec.dt))))
            frames = [painter.frame(t, trail=20) for t in range(first, last + 1, step)]
            frames[0].save(tmp, format="GIF", save_all=True, append_images=frames[1:],
                           duration=int(round(1000 * step * rec.dt)), loop=0, optimize=False)
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return out
