"""The paper's state: (ballCell, closest, dominance), all in the team's own frame.

Positions given to these functions must already be in the team's own (mirrored) frame,
in which the team attacks +x: the field is ``|x| <= half_length``, ``|y| <= half_width``,
the own goal at ``x = -half_length``.  Then one table serves either side.

- ``ballCell``: the ball's cell in a ``rows x cols`` grid (GD).  Column 0 is at the own
  goal (x = -half_length), column ``cols-1`` at the opponent goal; row 0 at
  ``y = -half_width``.  ``cell = row * cols + col``.  Points on or beyond a border are
  clamped into the border cells (the ball can sit a little past the West end wall).
- ``closest``: who is nearest to the ball, by centre distance: ``ME`` (0), ``TEAMMATE`` (1),
  ``OPPONENT`` (2).  Ties go to me, then to a teammate.
- ``dominance`` in the ball's cell: (teammates in the cell, the robot itself included when
  it is there) minus (opponents in the cell): ``OURS`` (2) if > 0, ``THEIRS`` (1) if < 0,
  ``EQUAL`` (0) if 0.  A robot is in a cell when its centre is.
- state index = ``(cell * 3 + closest) * 3 + dominance``, in ``0 .. rows*cols*9 - 1``.
- optionally (``LearnerConfig.state_ranks`` = R > 1, not the paper's) the robot's ``rank``
  by distance to the ball among the team's field players (0: nearest; ranks from R - 1 on
  share one value), which tells apart the three robots that the paper's state gives one
  state whenever a teammate is nearest: index ``paper_index * R + min(rank, R - 1)``.  With
  R = 1 the index is the paper's.

Everything is ``@njit``; only numpy and numba are needed.
"""

from __future__ import annotations

import math

from numba import njit

from antsoccer.sim.vec import CLEAR

ME, TEAMMATE, OPPONENT = 0, 1, 2
EQUAL, THEIRS, OURS = 0, 1, 2
CLOSEST_NAMES = ("me", "teammate", "opponent")
DOMINANCE_NAMES = ("equal", "theirs", "ours")


@njit(cache=True)
def cell_of(x, y, half_length, half_width, rows, cols):
    """The grid cell of the own-frame point (x, y)."""
    c = int(math.floor((x + half_length) / (2.0 * half_length) * cols))
    r = int(math.floor((y + half_width) / (2.0 * half_width) * rows))
    c = min(max(c, 0), cols - 1)
    r = min(max(r, 0), rows - 1)
    return r * cols + c


@njit(cache=True)
def closest_code(d_me, d_mate, d_opp):
    """ME / TEAMMATE / OPPONENT from the distances to the ball (use inf for nobody)."""
    if d_me <= d_mate and d_me <= d_opp:
        return ME
    if d_mate <= d_opp:
        return TEAMMATE
    return OPPONENT


@njit(cache=True)
def dominance_code(n_ours, n_theirs):
    """OURS (2) / THEIRS (1) / EQUAL (0) from the head counts in the ball's cell."""
    d = n_ours - n_theirs
    if d > 0:
        return OURS
    if d < 0:
        return THEIRS
    return EQUAL


@njit(cache=True)
def encode(cell, closest, dominance):
    return (cell * 3 + closest) * 3 + dominance


@njit(cache=True)
def decode(index):
    """(cell, closest, dominance) of a paper state index (R = 1; else pass ``index // R``)."""
    return index // 9, (index // 3) % 3, index % 3


@njit(cache=True, inline="always")
def field_rank(team, n_field, me, see_others):
    """Robot ``me``'s rank by distance to the ball among the field players
    ``team[:n_field]`` (rows as :func:`fill_picture` fills them: column 2 the squared
    distance, m^2): how many are strictly nearer, or as near with a lower row.  0 when
    ``see_others`` is False (robots see nobody)."""
    if not see_others:
        return 0
    q = team[me, 2]
    rank = 0
    for j in range(n_field):
        if j != me and (team[j, 2] < q or (team[j, 2] == q and j < me)):
            rank += 1
    return rank


@njit(cache=True, inline="always")
def with_rank(index, rank, ranks):
    """The state index extended by a rank (``ranks`` = R values; 1: the paper's index)."""
    if ranks <= 1:
        return index
    return index * ranks + min(rank, ranks - 1)


@njit(cache=True)
def state_of(bx, by, team, n_team, me, see_others, opps, n_opps, half_length, half_width,
             rows, cols):
    """The state index of robot ``me`` of a team, everything in the team's own frame.

    team: float64[>=n_team, >=2] positions (x, y) of the team's robots, the robot itself
    at row ``me``; opps: float64[>=n_opps, >=2] positions of the opponents.  With
    ``see_others`` False (the first tick of a game, when robots see nobody) only the
    robot itself and the ball count.
    """
    cell = cell_of(bx, by, half_length, half_width, rows, cols)
    mx = team[me, 0]
    my = team[me, 1]
    d_me = math.hypot(mx - bx, my - by)
    ours = 1 if cell_of(mx, my, half_length, half_width, rows, cols) == cell else 0
    d_mate = math.inf
    d_opp = math.inf
    theirs = 0
    if see_others:
        for i in range(n_team):
            if i == me:
                continue
            d = math.hypot(team[i, 0] - bx, team[i, 1] - by)
            d_mate = min(d_mate, d)
            if cell_of(team[i, 0], team[i, 1], half_length, half_width, rows, cols) == cell:
                ours += 1
        for i in range(n_opps):
            d = math.hypot(opps[i, 0] - bx, opps[i, 1] - by)
            d_opp = min(d_opp, d)
            if cell_of(opps[i, 0], opps[i, 1], half_length, half_width, rows, cols) == cell:
                theirs += 1
    return encode(cell, closest_code(d_me, d_mate, d_opp), dominance_code(ours, theirs))


@njit(cache=True, inline="always")
def fill_picture(rows_xy, n, bx, by, half_length, half_width, rows, cols):
    """Columns 2 and 3 of rows_xy[:n] (float64[>=n, >=4], own-frame (x, y) in columns 0
    and 1): each robot's squared centre distance to the ball (m^2) and its cell (as a
    float), what :func:`state_of` derives for every robot of a team, computed once a tick
    for :func:`state_from_picture`."""
    for i in range(n):
        x = rows_xy[i, 0]
        y = rows_xy[i, 1]
        dx = x - bx
        dy = y - by
        rows_xy[i, 2] = dx * dx + dy * dy
        rows_xy[i, 3] = float(cell_of(x, y, half_length, half_width, rows, cols))


@njit(cache=True)
def _clear(a, b):
    """Do the squared distances a and b order their hypot values as they order
    themselves (or are both infinite: nobody seen)?"""
    return a * CLEAR < b or b * CLEAR < a or (a == math.inf and b == math.inf)


@njit(cache=True, inline="always")
def state_from_picture(ball_cell, team, n_team, me, see_others, opps, n_opps, bx, by,
                       half_length, half_width, rows, cols):
    """:func:`state_of`, bit for bit, from rows filled by :func:`fill_picture` (team and
    opps: (x, y, squared distance to the ball, cell)) and the ball's cell.  Who is closest
    is read from squared distances (no hypot) wherever they are clearly apart; near a tie
    :func:`state_of` itself decides, with the very distances it compares."""
    q_me = team[me, 2]
    cell = float(ball_cell)
    ours = 1 if team[me, 3] == cell else 0
    q_mate = math.inf
    q_opp = math.inf
    theirs = 0
    if see_others:
        for i in range(n_team):
            if i == me:
                continue
            q_mate = min(q_mate, team[i, 2])
            if team[i, 3] == cell:
                ours += 1
        for i in range(n_opps):
            q_opp = min(q_opp, opps[i, 2])
            if opps[i, 3] == cell:
                theirs += 1
    if not (_clear(q_me, q_mate) and _clear(q_me, q_opp) and _clear(q_mate, q_opp)):
        return state_of(bx, by, team, n_team, me, see_others, opps, n_opps, half_length,
                        half_width, rows, cols)
    return encode(ball_cell, closest_code(q_me, q_mate, q_opp), dominance_code(ours, theirs))


def split_index(index, ranks: int = 1):
    """(cell, closest, dominance, rank) of a state index (an int or an int array) of a
    state with ``ranks`` rank values (1: the paper's; rank 0)."""
    base, rank = divmod(index, ranks)
    return base // 9, (base // 3) % 3, base % 3, rank


def n_states(rows: int, cols: int, ranks: int = 1) -> int:
    return rows * cols * 9 * ranks


def cell_name(cell: int, cols: int) -> str:
    return f"cell{cell}(r{cell // cols},c{cell % cols})"


def state_names(rows: int, cols: int, ranks: int = 1) -> list[str]:
    """Readable names, e.g. ``cell4(r1,c1)/me/ours`` (``.../rank2`` with ranks > 1), in
    state-index order."""
    out = []
    for s in range(n_states(rows, cols, ranks)):
        cell, cl, dom, rank = split_index(s, ranks)
        name = f"{cell_name(cell, cols)}/{CLOSEST_NAMES[cl]}/{DOMINANCE_NAMES[dom]}"
        out.append(name if ranks == 1 else f"{name}/rank{rank}")
    return out
