"""The ``antsoccer`` command line: one sub-command per module in :mod:`antsoccer.commands`.

Each command module defines ``NAME``, ``HELP``, ``add_arguments(parser)`` and
``run(args) -> int``.  User errors (:class:`~antsoccer.errors.AntsoccerError`) print one
line on stderr and exit with code 2; nothing prints a traceback for bad input.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from antsoccer import __version__
from antsoccer.errors import AntsoccerError

COMMANDS = (
    "play",
    "render",
    "replay_teambots",
    "bench",
    "teams",
    "tournament",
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
    parser = _Parser(prog="antsoccer", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"antsoccer {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for module_name in COMMANDS:
        mod = importlib.import_module(f"antsoccer.commands.{module_name}")
        p = sub.add_parser(mod.NAME, help=mod.HELP, description=mod.HELP)
        mod.add_arguments(p)
        p.set_defaults(_run=mod.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2
    try:
        return int(args._run(args) or 0)
    except AntsoccerError as exc:
        print(f"antsoccer {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"antsoccer {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into `head` and the like
        sys.stderr.close()
        return 0


if __name__ == "__main__":
    sys.exit(main())
