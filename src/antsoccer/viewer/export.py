"""Export a recording as a PNG (one frame), an animated GIF or an MP4 video.

MP4 needs the optional extra ``video`` (``pip install "antsoccer[video]"``, which brings
imageio-ffmpeg and its own ffmpeg binary); it is imported only when an MP4 is asked for.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

from antsoccer.errors import ConfigError
from antsoccer.recording import Recording
from antsoccer.viewer.draw import FieldPainter, check_overlays

FORMATS = (".png", ".gif", ".mp4")
MP4_HINT = 'pip install "antsoccer[video]"  (or: pip install imageio-ffmpeg)'


def frame_range(rec: Recording, start_s: float | None, stop_s: float | None) -> tuple[int, int]:
    """Tick range [first, last] for times in seconds (None: the whole game)."""
    first = 0 if start_s is None else int(round(start_s / rec.dt))
    last = rec.n_ticks - 1 if stop_s is None else int(round(stop_s / rec.dt))
    if not 0 <= first <= last < rec.n_ticks:
        raise ConfigError(f"--from/--to must lie within 0..{(rec.n_ticks - 1) * rec.dt:g} s "
                          f"with from <= to, got {start_s}..{stop_s}")
    return first, last


def _imageio_ffmpeg():
    try:
        import imageio_ffmpeg
    except ImportError:
        raise ConfigError(f"MP4 output needs imageio-ffmpeg, which is not installed: "
                          f"{MP4_HINT}; or write a .gif") from None
    return imageio_ffmpeg


def export(rec: Recording, out: str | Path, start_s=None, stop_s=None, width: int = 640,
           fps: int | None = None, overlays=()) -> Path:
    """Write `out`: .png the last frame of the range; .gif the range at `fps` (default 10);
    .mp4 the range at `fps` (default 20, real time at the default dt)."""
    out = Path(out)
    suffix = out.suffix.lower()
    if suffix not in FORMATS:
        raise ConfigError(f"--out must end in .png, .gif or .mp4, got {out.name!r}")
    overlays = check_overlays(overlays)
    first, last = frame_range(rec, start_s, stop_s)
    ffmpeg = _imageio_ffmpeg() if suffix == ".mp4" else None
    fps = fps or (20 if suffix == ".mp4" else 10)
    painter = FieldPainter(rec, width=width, overlays=overlays)
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=out.name + ".", suffix=suffix, dir=out.parent)
    os.close(fd)
    step = max(1, int(round(1.0 / (fps * rec.dt))))
    ticks = range(first, last + 1, step)
    try:
        if suffix == ".png":
            painter.frame(last, trail=40, overlays=overlays).save(tmp, format="PNG")
        elif suffix == ".gif":
            frames = [painter.frame(t, trail=20, overlays=overlays) for t in ticks]
            frames[0].save(tmp, format="GIF", save_all=True, append_images=frames[1:],
                           duration=int(round(1000 * step * rec.dt)), loop=0, optimize=False)
        else:
            _write_mp4(ffmpeg, tmp, painter, ticks, fps, overlays)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp made it private; an image is not
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return out


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _write_mp4(ffmpeg, path: str, painter: FieldPainter, ticks, fps: int, overlays) -> None:
    # yuv420p needs even sides: pad (never scale) with the frame's dark border colour
    w, h = painter.width + painter.width % 2, painter.height + painter.height % 2
    writer = ffmpeg.write_frames(path, (w, h), fps=fps, macro_block_size=2, quality=7,
                                 ffmpeg_log_level="error")
    writer.send(None)
    try:
        for t in ticks:
            img = np.asarray(painter.frame(t, trail=20, overlays=overlays), dtype=np.uint8)
            if img.shape[:2] != (h, w):
                padded = np.empty((h, w, 3), np.uint8)
                padded[:] = (20, 60, 30)
                padded[: img.shape[0], : img.shape[1]] = img
                img = padded
            writer.send(np.ascontiguousarray(img))
    finally:
        writer.close()
