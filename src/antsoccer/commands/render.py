"""``antsoccer render FILE --out game.gif|game.mp4|game.png``: draw a recorded game."""

from __future__ import annotations

from antsoccer import limits
from antsoccer.commands.common import positive_int
from antsoccer.errors import ConfigError
from antsoccer.fileio import check_output_file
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
    p.add_argument("--width", type=limits.width, default=640,
                   help=f"image width in pixels, {limits.MIN_WIDTH}..{limits.MAX_WIDTH} "
                        "(default 640; the height follows the field)")
    p.add_argument("--fps", type=positive_int, default=None,
                   help="frames per second (default: GIF 10, MP4 20)")
    p.add_argument("--overlays", default="", metavar="LIST",
                   help="comma-separated overlays: grid (the learner's GD grid, the ball's "
                        "cell and its dominance), actions (learning robots' action and "
                        "state), vectors (commanded heading and speed), roles (MarketTeam's "
                        "roles), or all")


def check_animation_size(rec: Recording, args) -> int:
    """An animation keeps every frame in memory until it is written: bound frames x pixels
    before drawing any.  Returns the number of frames (a PNG is one)."""
    if not str(args.out).lower().endswith((".gif", ".mp4")):
        return 1
    first = 0 if args.start is None else max(0, int(round(args.start / rec.dt)))
    last = rec.n_ticks - 1 if args.stop is None else int(round(args.stop / rec.dt))
    fps = args.fps or (20 if str(args.out).lower().endswith(".mp4") else 10)
    step = max(1, int(round(1.0 / (fps * rec.dt))))
    frames = max(0, last - first) // step + 1
    # the field is about 1.8:1 (length:width with the border): height ~ 0.6 x width
    nbytes = frames * args.width * int(args.width * 0.6) * 3
    if frames > limits.MAX_FRAMES or nbytes > limits.MAX_ANIMATION_BYTES:
        raise ConfigError(
            f"that animation would be {frames:,} frames of {args.width} pixels wide "
            f"(~{nbytes / 2**30:.1f} GiB in memory); the limits are {limits.MAX_FRAMES:,} "
            f"frames and {limits.MAX_ANIMATION_BYTES // 2**30} GiB: lower --fps or --width, "
            "or render a part with --from/--to")
    return frames


def run(args) -> int:
    from antsoccer.viewer.draw import check_overlays
    from antsoccer.viewer.export import export

    overlays = check_overlays(args.overlays)  # refuse a typo before reading anything
    check_output_file(args.out, "--out", make_folder=True)  # a file of the user's: refused
    rec = Recording.load(args.file)
    frames = check_animation_size(rec, args)
    from antsoccer.notice import SlowNotice

    # an animation takes a while: say what is going on (nothing when it is quick)
    with SlowNotice(f"drawing {frames:,} frame(s) {args.width} pixels wide into {args.out}"):
        out = export(rec, args.out, args.start, args.stop, width=args.width, fps=args.fps,
                     overlays=overlays)
    print(f"wrote {out}")
    return 0
