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


def log_path(stem: str, folder: Path = TEAMBOTS) -> Path:
    path = folder / f"{stem}.log.gz"
    if not path.is_file():
        pytest.skip(f"original TeamBots logs not found at {folder} (they live in ../shared "
                    "beside the repository, as in CI; a fresh clone does not have them)")
    return path


_LOGS: dict = {}


def load_log(stem: str, folder: Path = TEAMBOTS):
    """The parsed log ``folder/stem.log.gz``, read once per session (a skip if absent)."""
    from antsoccer.sim.teambots_log import read_log

    path = log_path(stem, folder)
    if path not in _LOGS:
        _LOGS[path] = read_log(path)
    return _LOGS[path]


@pytest.fixture(scope="session")
def teambots_logs():
    """Parsed logs, read once per session: stem -> TeamBotsLog."""
    return load_log
