"""Shared fixtures: where the original TeamBots logs are (CI has ../shared beside the clone)."""

from __future__ import annotations

from pathlib import Path

import pytest

SHARED = Path(__file__).resolve().parents[2] / "shared"
TEAMBOTS = SHARED / "data" / "teambots"

#: The six shared original games: (file stem, seed, West team, East team, final score W-E).
LOGS = [
    ("bs1", 1, "brian", "schema", (6, 7)),
    ("g_GoToBall_BasicTeam", 2, "gotoball", "basic", (11, 9)),
    ("g_AIKHomoG_SchemaDemo", 4, "aik", "schema", (4, 1)),
    ("g_BrianTeam_BasicTeam", 8, "brian", "basic", (9, 10)),
    ("g_SchemaDemo_BasicTeam", 9, "schema", "basic", (19, 7)),
    ("h_BrianTeam_BrianTeam", 13, "brian", "brian", (0, 0)),
]


def log_path(stem: str) -> Path:
    path = TEAMBOTS / f"{stem}.log.gz"
    if not path.is_file():
        pytest.skip(f"original TeamBots logs not found at {TEAMBOTS} (they live in ../shared "
                    "beside the repository, as in CI; a fresh clone does not have them)")
    return path


@pytest.fixture(scope="session")
def teambots_logs():
    """Parsed logs, read once per session: {stem: TeamBotsLog}."""
    from antsoccer.sim.teambots_log import read_log

    cache = {}

    def get(stem):
        if stem not in cache:
            cache[stem] = read_log(log_path(stem))
        return cache[stem]

    return get
