"""``antsoccer render FILE --out game.gif|game.png``: draw a recorded game."""

from __future__ import annotations

from antsoccer.commands.common import positive_int
from antsoccer.recording import Recording

NAME = "render"
HELP = "draw a recorded game as an animated GIF or a PNG"


def add_arguments(p) -> None:
    p.add_argument("file", help="a recording made by `antsoccer play --record`")
    p.add_argument("--out", required=True, help="output file: .gif (animation) or .png")
    p.add_argument("--from", dest="start", type=float, default=None, metavar="T",
                   help="start time in seconds")
    p.add_argument("--to", dest="stop", type=float, default=None, metavar="T",
                   help="end time in seconds (a PNG shows this moment)")
    p.add_argument("--width", type=positive_int, default=640, help="image width in pixels")
    p.add_argument("--fps", type=positive_int, default=10, help="GIF frames per second")


def run(args) -> int:
    from antsoccer.viewer.export import export

    rec = Recording.load(args.file)
    out = export(rec, args.out, args.start, args.stop, width=args.width, fps=args.fps)
    print(f"wrote {out}")
    return 0
