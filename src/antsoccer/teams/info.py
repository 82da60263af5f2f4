"""What a team writes in a recording's ``aux`` labels: its ``team_info`` (see
:mod:`antsoccer.recording` for the format; the recording itself knows no team).

A team provides its ``team_info`` by, in this order of precedence:

- a ``team_info`` attribute on a Python :class:`~antsoccer.teams.base.Team` (a dict or a
  callable ``(cfg, side) -> dict``);
- a provider registered with :func:`register_team_info` under its name;
- a ``team_info(cfg, side, memory)`` function or a ``TEAM_INFO`` dict in its module
  ``antsoccer.teams.<name>`` (e.g. MarketTeam's ``TEAM_INFO``).
"""

from __future__ import annotations

import importlib
import re
from collections.abc import Callable

from antsoccer.recording import BRAITENBERG_ACTIONS

#: team name -> fn(cfg, side, memory) -> dict | None (memory: the team's (fmem, imem))
_TEAM_INFO: dict[str, Callable] = {}


def register_team_info(name: str, fn: Callable) -> None:
    """Let a team describe its aux labels in recordings: ``fn(cfg, side, memory) -> dict``."""
    _TEAM_INFO[name.lower()] = fn


def _module_info(name: str, cfg, side, memory):
    """A team module's own description: ``team_info(cfg, side, memory)`` or ``TEAM_INFO``
    in ``antsoccer.teams.<name>``."""
    if not re.fullmatch(r"[a-z][a-z0-9_]*", name):
        return None
    try:
        mod = importlib.import_module(f"antsoccer.teams.{name}")
    except ImportError:
        return None
    fn = getattr(mod, "team_info", None)
    if callable(fn):
        return fn(cfg, side, memory)
    info = getattr(mod, "TEAM_INFO", None)
    return dict(info) if isinstance(info, dict) else None


def _braitenberg_info(cfg, side, memory):
    """The learning team: its module's TEAM_INFO (if any), with the grid of its memory."""
    from antsoccer.teams import braitenberg as B

    info = _module_info("braitenberg", cfg, side, memory) or {}
    info.setdefault("kind", "braitenberg")
    info.setdefault("actions", list(BRAITENBERG_ACTIONS))
    rows, cols = info.get("grid", (3, 3))
    ranks = info.get("ranks", 1)
    if memory is not None:
        fmem, imem = memory
        if len(imem) > max(B.IM_ROWS, B.IM_COLS) and imem[B.IM_ROWS] > 0:
            rows, cols = int(imem[B.IM_ROWS]), int(imem[B.IM_COLS])
            ranks = int(fmem[B.LT.L_RANKS])
    info["grid"] = [int(rows), int(cols)]
    info["ranks"] = int(ranks)
    return info


register_team_info("braitenberg", _braitenberg_info)
register_team_info("braitenberg-fresh", _braitenberg_info)


def team_info_of(name: str, cfg=None, side: int = 0, memory=None, team=None) -> dict | None:
    """The team_info of one side (see the module docstring for where it comes from), or
    None.  Never raises: a failing provider gives None (the recording is worth more than
    its labels)."""
    try:
        attr = getattr(team, "team_info", None) if team is not None else None
        if attr is not None:
            return attr(cfg, side) if callable(attr) else dict(attr)
        fn = _TEAM_INFO.get(str(name).lower())
        if fn is not None:
            return fn(cfg, side, memory)
        return _module_info(str(name).lower(), cfg, side, memory)
    except Exception:
        return None


def game_team_info(game) -> list:
    """[west, east] team_info of a :class:`~antsoccer.match.Game` (for its recording)."""
    return [team_info_of(game.names[s], game.cfg, s, game.mems[s], game.objs[s])
            for s in (0, 1)]
