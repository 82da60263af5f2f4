"""``antsoccer watch WEST EAST``: a game played live in the browser, at real time.

A local web server (127.0.0.1 only; a free port unless ``--port``) steps the game tick by
tick and streams the frames to the page (Server-Sent Events); the page pauses, steps,
changes the speed (x0.25 .. x32) and restarts the game.  ``--table FILE`` gives the
learning team (``braitenberg``) an experience table to start from; it keeps learning
while you watch, and the page's heatmap lights up the entries it updates.
"""

from __future__ import annotations

from antsoccer.commands.common import (
    add_match_arguments,
    load_user_teams,
    match_config,
    seed_argument,
    team_module_argument,
)

NAME = "watch"
HELP = "watch a game live in the browser (local web server)"


def add_arguments(p) -> None:
    p.add_argument("west", help="West team (registry name, see `antsoccer teams`)")
    p.add_argument("east", help="East team")
    seed_argument(p, "the game's seed, 0..2**63-1 (default 0)")
    add_match_arguments(p)
    team_module_argument(p)
    p.add_argument("--table", metavar="FILE", default=None,
                   help="experience table for the learning team (braitenberg), written by "
                        "`antsoccer train`")
    p.add_argument("--speed", type=float, default=1.0,
                   help="initial speed, 0.25 .. 32 (default 1: real time)")
    p.add_argument("--paused", action="store_true", help="start paused")
    add_server_arguments(p)


def add_server_arguments(p) -> None:
    p.add_argument("--port", type=int, default=0,
                   help="port on 127.0.0.1 (default: a free one; the URL is printed)")
    p.add_argument("--open", action="store_true", help="open the page in a web browser")


def run(args) -> int:
    from antsoccer.live import LiveGame
    from antsoccer.teams.registry import get_team
    from antsoccer.viewer.server import LiveApp, make_server, run_until_interrupted

    load_user_teams(args)
    west, east = get_team(args.west).name, get_team(args.east).name
    cfg = match_config(args)

    def make_game():
        return LiveGame(west, east, args.seed, cfg, table=args.table)

    server = make_server(None, args.port)  # claim the port before the (slower) game
    try:
        app = LiveApp(make_game, title=f"{west} vs {east}, seed {args.seed}",
                      speed=args.speed, playing=not args.paused)
    except BaseException:
        server.server_close()
        raise
    server.RequestHandlerClass.app = app
    return run_until_interrupted(server, open_browser=args.open)
