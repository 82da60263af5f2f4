"""Argument types and helpers shared by the sub-commands."""

from __future__ import annotations

import argparse
import json
import sys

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
    p.add_argument("--length", type=positive_float, default=default_length, metavar="SECONDS",
                   help=f"game length in simulated seconds (default {default_length:g}; "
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
    """A rich progress bar on stderr (quiet when disabled or not a terminal)."""
    from rich.console import Console
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    console = Console(stderr=True)
    return Progress(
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
