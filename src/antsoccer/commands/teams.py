"""``antsoccer teams``: list the registered teams."""

from __future__ import annotations

from antsoccer.teams.registry import all_teams

NAME = "teams"
HELP = "list the teams that every command accepts by name"


def add_arguments(p) -> None:
    pass


def run(args) -> int:
    for spec in all_teams():
        aliases = f" (also: {', '.join(spec.aliases)})" if spec.aliases else ""
        print(f"{spec.name:<12} {spec.description}{aliases}")
    return 0
