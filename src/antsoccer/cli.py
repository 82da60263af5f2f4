"""The ``antsoccer`` command line: one sub-command per module in :mod:`antsoccer.commands`.

Each command module defines ``NAME``, ``HELP``, ``add_arguments(parser)`` and
``run(args) -> int``.  User errors (:class:`~antsoccer.errors.AntsoccerError`) and the
system's refusals (OSError: a full disk, a permission) print one line on stderr and exit
with code 2; Ctrl-C prints one line and exits with 130; nothing prints a traceback for
bad input.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from antsoccer import __version__
from antsoccer.errors import AntsoccerError, Interrupted

DESCRIPTION = """\
Soccer Without Intelligence (Mericli & Akin, 2008): the TeamBots SoccerBots world, bit
for bit and compiled, and the paper's learning team.  Play and watch games, train the
learning team, and reproduce the paper's experiment.

First steps:
  antsoccer play brian schema --games 3     three games between two classic teams
  antsoccer watch brian market              a game live in the browser
  antsoccer reproduce --quick               the paper's curriculum, Figure 5 and a report
  antsoccer teams                           every team name the commands accept

`antsoccer COMMAND --help` describes each command.  The first run of a pair of teams
compiles its game loop (about a minute); later runs load it from the cache."""

COMMANDS = (
    "play",
    "render",
    "replay_teambots",
    "bench",
    "teams",
    "tournament",
    "ladder",
    "reproduce",
    "export",
    "sweep",
    "train",
    "table",
    "watch",
    "view",
    "tune",
)


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit code 2 (argparse's own convention)
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="antsoccer", description=DESCRIPTION,
                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"antsoccer {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for module_name in COMMANDS:
        mod = importlib.import_module(f"antsoccer.commands.{module_name}")
        p = sub.add_parser(mod.NAME, help=mod.HELP, description=mod.HELP)
        mod.add_arguments(p)
        p.set_defaults(_run=mod.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    try:
        parser = build_parser()
        args = parser.parse_args(argv)
    except KeyboardInterrupt:  # Ctrl-C before the command started
        print("antsoccer: interrupted", file=sys.stderr)
        return 130
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2
    try:
        return int(args._run(args) or 0)
    except AntsoccerError as exc:
        print(f"antsoccer {args.command}: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except Interrupted as exc:
        print(f"antsoccer {args.command}: {_one_line(exc)}", file=sys.stderr)
        return 130
    except KeyboardInterrupt:
        print(f"antsoccer {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into `head` and the like
        sys.stderr.close()
        return 0
    except OSError as exc:  # the system said no: a full disk, a permission, a bad path
        from antsoccer.fileio import no_room

        if no_room(exc):  # the same line as a DiskFullError's
            what = f"cannot write {exc.filename}: " if exc.filename else ""
            print(f"antsoccer {args.command}: error: {what}{no_room(exc)}; free some space "
                  "(or raise the limit) and run the command again", file=sys.stderr)
            return 2
        where = f" ({exc.filename})" if exc.filename else ""
        print(f"antsoccer {args.command}: error: {exc.strerror or exc}{where}", file=sys.stderr)
        return 2


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split())


if __name__ == "__main__":
    sys.exit(main())
