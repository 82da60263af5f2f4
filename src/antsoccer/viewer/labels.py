"""What the teams' aux labels mean, for the viewers: one source for Pillow and the web page.

A recording's ``meta["team_info"]`` (see :mod:`antsoccer.recording`) says per side what
``aux`` holds; older recordings (or teams that do not say) fall back on the team's name:
``braitenberg`` (aux[k, 0] action 0..5, aux[k, 1] state index, grid 3 x 3) and ``market``
(aux[k, 0] role 0..3).  Anything else has no labels.
"""

from __future__ import annotations

import math

from antsoccer.recording import BRAITENBERG_ACTIONS, MARKET_ROLES

#: overlays of ``antsoccer render --overlays`` (the web page has these and a heatmap)
OVERLAYS = ("grid", "actions", "vectors", "roles")

ACTION_SHORT = ("attack", "support", "defend", "pass-cl", "pass-fw", "goalie")
ACTION_COLOURS = ((235, 55, 55), (0, 215, 215), (175, 95, 240), (255, 255, 255),
                  (255, 85, 200), (150, 150, 150))
ROLE_COLOURS = ((150, 150, 150), (235, 55, 55), (175, 95, 240), (255, 85, 200))
CLOSEST_NAMES = ("me", "teammate", "opponent")
DOMINANCE_NAMES = ("equal", "theirs", "ours")
#: the state in words (viewers): who is nearest the ball, who outnumbers whom in its cell
CLOSEST_WORDS = ("I am nearest the ball", "a teammate is nearest", "an opponent is nearest")
DOMINANCE_WORDS = ("even in the ball's cell", "more of them in the ball's cell",
                   "more of us in the ball's cell")
MAX_GRID = 12


def _grid(value) -> list[int]:
    try:
        rows, cols = (int(v) for v in value)
    except (TypeError, ValueError):
        return [3, 3]
    if not (1 <= rows <= MAX_GRID and 1 <= cols <= MAX_GRID):
        return [3, 3]
    return [rows, cols]


def side_info(meta: dict, side: int) -> dict:
    """The normalised team_info of one side: kind "braitenberg", "market" or None."""
    infos = meta.get("team_info")
    info = infos[side] if isinstance(infos, list) and len(infos) == 2 else None
    teams = meta.get("teams") or ["", ""]
    name = str(teams[side]).lower() if side < len(teams) else ""
    kind = info.get("kind") if isinstance(info, dict) else None
    if kind is None and name in ("braitenberg", "market"):
        kind, info = name, {}
    if kind == "braitenberg":
        actions = info.get("actions")
        if not (isinstance(actions, list) and len(actions) >= 5):
            actions = list(BRAITENBERG_ACTIONS)
        ranks = info.get("ranks", 1)
        return {"kind": "braitenberg", "grid": _grid(info.get("grid", (3, 3))),
                "ranks": ranks if isinstance(ranks, int) and 1 <= ranks <= 4 else 1,
                "actions": [str(a) for a in actions]}
    if kind == "market":
        roles = info.get("roles")
        if not (isinstance(roles, list) and len(roles) >= 1):
            roles = list(MARKET_ROLES)
        return {"kind": "market", "roles": [str(r) for r in roles]}
    return {"kind": kind if isinstance(kind, str) else None}


def side_infos(meta: dict) -> list[dict]:
    return [side_info(meta, 0), side_info(meta, 1)]


def learner_side(infos: list[dict]) -> int | None:
    """The first side whose team is the learning team (its grid is the one drawn)."""
    for side in (0, 1):
        if infos[side]["kind"] == "braitenberg":
            return side
    return None


def decode_state(index: int, rows: int, cols: int, ranks: int = 1
                 ) -> tuple[int, int, int, int, int]:
    """(cell, row, col, closest, dominance) of a state index (the team's own frame)."""
    index = int(index) // ranks
    cell, closest, dom = index // 9, (index // 3) % 3, index % 3
    return cell, cell // cols, cell % cols, closest, dom


def state_text(index: int, rows: int, cols: int, ranks: int = 1) -> str:
    """A state in words: "ball in cell 4; an opponent is nearest; more of us in the ball's
    cell" (cells numbered in the team's own frame, 0 at its own goal's left corner; with
    ranks > 1 also the robot's rank by distance to the ball)."""
    if not 0 <= int(index) < rows * cols * 9 * ranks:
        return "-"
    cell, _, _, cl, dom = decode_state(index, rows, cols, ranks)
    text = f"ball in cell {cell}; {CLOSEST_WORDS[cl]}; {DOMINANCE_WORDS[dom]}"
    return text if ranks == 1 else f"{text}; rank {int(index) % ranks}"


def cell_of(x: float, y: float, L: float, W: float, rows: int, cols: int) -> tuple[int, int]:
    """(row, col) of a field-frame point in the grid, clamped (as the learner's state)."""
    c = int(math.floor((x + L) / (2.0 * L) * cols))
    r = int(math.floor((y + W) / (2.0 * W) * rows))
    return min(max(r, 0), rows - 1), min(max(c, 0), cols - 1)


def own_cell_index(row: int, col: int, rows: int, cols: int, side: int) -> int:
    """The ballCell index of a field-frame (row, col) as the team on `side` numbers it
    (East's frame is the field rotated by pi)."""
    if side == 1:
        row, col = rows - 1 - row, cols - 1 - col
    return row * cols + col


def _hex(rgb) -> str:
    return "#" + "".join(f"{int(v):02x}" for v in rgb)


def page_labels() -> dict:
    """The names and colours the web page uses (so both viewers agree)."""
    hexes = [_hex(c) for c in ACTION_COLOURS]
    return {
        "overlays": list(OVERLAYS) + ["heatmap", "trail"],
        "actions": list(BRAITENBERG_ACTIONS), "action_short": list(ACTION_SHORT),
        "action_colours": hexes,
        "roles": list(MARKET_ROLES),
        "role_colours": [_hex(c) for c in ROLE_COLOURS],
        "closest": list(CLOSEST_NAMES), "dominance": list(DOMINANCE_NAMES),
        "closest_words": list(CLOSEST_WORDS), "dominance_words": list(DOMINANCE_WORDS),
    }
