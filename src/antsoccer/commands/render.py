"""``antsoccer render FILE --out game.gif|game.mp4|game.png``: draw a recorded game."""

from __future__ import annotations

from antsoccer.commands.common import positive_int
from antsoccer.recording import Recording

NAME = "render"
HELP = "draw a recorded game as an animated GIF, an MP4 video or a PNG"


def add_arguments(p) -> None:
    p.add_argument("file", help="a recording made by `antsoccer play --record`")
    p.add_argument("--out", required=True,
                   help="output file: .gif (animation), .mp4 (video; needs the `video` extra: "
                        'pip install "antsoccer[video]") or .png (one frame)')
    p.add_argument("--from", dest="start", type=float, default=None, metavar="T",
                   help="start time in seconds")
    p.add_argument("--to", dest="stop", type=float, default=None, metavar="T",
                   help="end time in seconds (a PNG shows this moment)")
    p.add_argument("--width", type=positive_int, default=640, help="image width in pixels")
    p.add_argument("--fps", type=positive_int, default=None,
                   help="frames per second (default: GIF 10, MP4 20)")
    p.add_argument("--overlays", default="", metavar="LIST",
                   help="comma-separated overlays: grid (the learner's GD grid, the ball's "
                        "cell and its dominance), actions (learning robots' action and "
                        "state), vectors (commanded heading and speed), roles (MarketTeam's "
                        "roles), or all")


def run(args) -> int:
    from antsoccer.viewer.draw import check_overlays
    from antsoccer.viewer.export import export

    overlays = check_overlays(args.overlays)  # refuse a typo before reading anything
    rec = Recording.load(args.file)
    out = export(rec, args.out, args.start, args.stop, width=args.width, fps=args.fps,
                 overlays=overlays)
    print(f"wrote {out}")
    return 0
