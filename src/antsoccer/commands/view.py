"""``antsoccer view FILE|RUN_DIR``: recorded games in the browser.

A local web server (127.0.0.1 only) serves the page and the recordings: a timeline to
scrub, previous / next goal, speed, keyboard shortcuts, the overlays; for a folder, the
list of every recording (*.npz) found under it.
"""

from __future__ import annotations

from antsoccer.commands.watch import add_server_arguments

NAME = "view"
HELP = "view recorded games in the browser (local web server)"


def add_arguments(p) -> None:
    p.add_argument("target", metavar="FILE|RUN_DIR",
                   help="a recording (.npz) or a folder searched for recordings")
    add_server_arguments(p)


def run(args) -> int:
    import sys

    from antsoccer.viewer.server import ViewApp, make_server, run_until_interrupted

    app = ViewApp(args.target)
    for line in app.skipped[:5]:
        print(f"skipped {line}", file=sys.stderr)
    if len(app.skipped) > 5:
        print(f"skipped {len(app.skipped) - 5} more unreadable files", file=sys.stderr)
    server = make_server(app, args.port)
    return run_until_interrupted(server, open_browser=args.open)
