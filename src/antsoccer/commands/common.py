"""Argument types and helpers shared by the sub-commands."""

from __future__ import annotations

import argparse
import json
import sys

from antsoccer import limits
from antsoccer.config import MAX_TEAM_SIZE, MatchConfig, RulesConfig
from antsoccer.errors import ConfigError


def positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value <= 0:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {value}")
    return value


def positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}") from None
    if not value > 0 or value != value or value == float("inf"):
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text}")
    return value


def team_size(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a team size 1..{MAX_TEAM_SIZE}, got {text!r}"
                                         ) from None
    if not 1 <= value <= MAX_TEAM_SIZE:
        raise argparse.ArgumentTypeError(f"team size must be in 1..{MAX_TEAM_SIZE}, got {value}")
    return value


def add_match_arguments(p: argparse.ArgumentParser, default_length: float = 120.0) -> None:
    """--length, --team-size, --field, --profile: the world of a game."""
    p.add_argument("--length", type=limits.game_seconds, default=default_length,
                   metavar="SECONDS",
                   help=f"game length in simulated seconds, at most "
                        f"{limits.MAX_GAME_SECONDS:g} (default {default_length:g}; "
                        "TeamBots' standard is 600)")
    p.add_argument("--team-size", type=team_size, default=5, metavar="N",
                   help="robots per side, 1..11 (default 5)")
    p.add_argument("--field", default=None, metavar="LxW",
                   help="field size in metres, e.g. 2.74x1.525 (the default)")
    p.add_argument("--profile", default="teambots", choices=("teambots", "symmetric"),
                   help="physics profile: the original with its quirks (default) or symmetric")


def match_config(args) -> MatchConfig:
    field = {}
    if args.field:
        try:
            length, width = (float(v) for v in args.field.lower().split("x"))
        except ValueError:
            raise ConfigError(f"--field must look like LENGTHxWIDTH, e.g. 2.74x1.525, "
                              f"got {args.field!r}") from None
        field = {"half_length": length / 2, "half_width": width / 2}
    from antsoccer.config import FieldConfig

    return MatchConfig(
        field=FieldConfig(**field) if field else FieldConfig(),
        rules=RulesConfig(length_s=args.length),
        profile=args.profile,
        west_size=args.team_size,
        east_size=args.team_size,
    )


def print_json(obj) -> None:
    json.dump(obj, sys.stdout, indent=2)
    sys.stdout.write("\n")


def progress(enabled: bool = True):
    """A rich progress bar on stderr; when stderr is not a terminal (a pipe, a log file),
    a plain progress line every few seconds instead (see :mod:`antsoccer.notice`).
    Nothing at all when disabled (e.g. --json)."""
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    from antsoccer.notice import PlainProgress

    class _Progress(Progress):
        plain = None

        def start(self):
            super().start()
            if enabled and not self.console.is_terminal:
                self.plain = PlainProgress(self)
                self.plain.start()

        def stop(self):
            if self.plain is not None:
                self.plain.stop()
            super().stop()

    console = Console(stderr=True)
    return _Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("eta"),
        TimeRemainingColumn(),
        console=console,
        disable=not enabled or not console.is_terminal,
        transient=True,
    )


def seed_argument(p: argparse.ArgumentParser, help_text: str) -> None:
    """--seed: 0..2**63-1 (Java long seeds; refused outside with one line)."""
    p.add_argument("--seed", type=limits.seed, default=0, help=help_text)


def workers_argument(p: argparse.ArgumentParser, help_text: str | None = None) -> None:
    """--workers: 1 .. 4 x the cores (more would only queue for the cores)."""
    p.add_argument("--workers", type=limits.workers, default=None, metavar="W",
                   help=help_text or f"parallel processes, 1..{limits.max_workers()} "
                                     "(default: all cores)")


def team_module_argument(p: argparse.ArgumentParser) -> None:
    """--team-module FILE.py:Class (repeatable): a user's team, playable by its name."""
    p.add_argument("--team-module", action="append", default=[], metavar="FILE.py:Class",
                   help="load a team of your own (a subclass of antsoccer.Team) from a Python "
                        "file; it plays under the class's `name`; repeatable")


def load_user_teams(args) -> None:
    from antsoccer.teams.user import load_team_modules

    load_team_modules(getattr(args, "team_module", None))
