"""The paper's rewards: immediate (magnitude I) and delayed (magnitude D).

**Immediate** (:func:`action_reward`), given when a robot's action ends (at its next
decision).  The paper rewards an action "whether it pushed the ball closer to the opponent
goal, or one of the teammates or the robot itself touching the ball again in the next
step", and punishes the ball going back or an opponent getting it.  Over the action's
duration, with *progress* the metres the ball came closer to the opponent goal:

- ``progress`` (the default): +I if progress >= threshold, -I if <= -threshold, else 0;
  nobody's touches count (docs/learning.md: touch terms rank "everyone supports" above
  "everyone attacks");
- ``team_touch`` (the paper as written, ``--param preset=paper``): good = progress, or
  the robot or a teammate touched the ball; bad = the ball went back, or an opponent
  touched it; reward ``I * (good - bad)``;
- ``own_touch`` (the first implementation): as team_touch, but nothing unless the robot
  itself touched the ball;
- ``own_progress``: progress, only for actions in which the robot touched the ball;
- ``progress_linear``: I per metre of progress (potential-based shaping).

**Delayed** (:func:`apply_delayed`, :func:`apply_delayed_once`): when a goal is scored,
the last HS (state, action) entries of each robot's history are rewarded (goal scored)
or punished (goal received), each inversely proportional to its temporal distance from
the last action: the k-th most recent entry (k = 1 the latest) gets ``D / k``, added as
``Q += alpha * (+-D / k)`` or, bounded, as a step ``Q += alpha / k * (+-D - Q)``; per
robot's history, or once per shared table entry.

A history is a ring buffer of ``HS`` flat table indices ``s * n_actions + a`` (an entry is
added when the robot's (state, action) changes) with a head (next write position) and a
count.  Only numpy and numba here.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from antsoccer.sim.sensing import last_toucher, side_of

#: immediate reward modes (``LearnerConfig.immediate_reward_mode``), as compiled codes
REWARD_MODES = ("own_touch", "team_touch", "progress", "progress_linear", "own_progress")
OWN_TOUCH, TEAM_TOUCH, PROGRESS, PROGRESS_LINEAR, OWN_PROGRESS = range(5)


@njit(cache=True)
def action_reward(progress, threshold, self_touch, mate_touch, opp_touch, magnitude, mode):
    """The immediate reward of one finished action (see the module docstring).

    mode: OWN_TOUCH (only the robot's own ball play counts), TEAM_TOUCH (the team's ball
    events), PROGRESS (+I / 0 / -I by the ball's progress alone, no touch terms) or
    PROGRESS_LINEAR (I per metre of progress) or OWN_PROGRESS (PROGRESS, for actions in
    which the robot itself touched the ball; 0 otherwise)."""
    if mode == OWN_TOUCH:
        if not self_touch:
            return 0.0
        return immediate_reward(progress, threshold, mate_touch, opp_touch, magnitude)
    if mode == TEAM_TOUCH:
        return immediate_reward(progress, threshold, self_touch or mate_touch, opp_touch,
                                magnitude)
    if mode == PROGRESS or (mode == OWN_PROGRESS and self_touch):
        return immediate_reward(progress, threshold, False, False, magnitude)
    if mode == OWN_PROGRESS:
        return 0.0
    return magnitude * progress


@njit(cache=True)
def immediate_reward(progress, threshold, our_touch, opp_touch, magnitude):
    """+I / 0 / -I: progress = how much closer (m) the ball came to the opponent goal."""
    good = 1 if (progress >= threshold and progress > 0.0) or our_touch else 0
    bad = 1 if (progress <= -threshold and progress < 0.0) or opp_touch else 0
    return magnitude * (good - bad)


def delayed_weights(n: int, magnitude: float) -> np.ndarray:
    """The delayed reward of the k-th most recent entry, k = 1..n: D / k."""
    return magnitude / np.arange(1, n + 1, dtype=np.float64)


@njit(cache=True)
def history_push(hist, size, head, count, entry):
    """Append entry unless it equals the latest one. Returns (head, count)."""
    if count > 0:
        latest = hist[(head - 1) % size]
        if latest == entry:
            return head, count
    hist[head] = entry
    return (head + 1) % size, min(count + 1, size)


@njit(cache=True)
def apply_delayed(q, hist, size, head, count, sign, magnitude, alpha, toward=False):
    """Q[entry_k] += alpha * sign * D / k for the k-th most recent history entry; with
    ``toward``, a step alpha / k towards the goal's value: Q += alpha / k (sign D - Q)."""
    for k in range(1, count + 1):
        entry = hist[(head - k) % size]
        if toward:
            q[entry] += alpha / k * (sign * magnitude - q[entry])
        else:
            q[entry] += alpha * sign * magnitude / k


@njit(cache=True, inline="always")
def touch_events(st, ph, side, first, n, mates, n_o, opps, see, bx, by, prev_lt, margin):
    """Who touched the ball in the last tick, for side `side` (robots first..first+n-1).

    mates float64[n, 2] / opps float64[n_o, 2]: positions (m, the team's own frame, like
    bx, by); a robot touches when its centre is within robot_radius + margin of the ball
    or it has just become the last toucher (prev_lt: the last toucher seen before; -1 for
    none); opponents count only when `see`.  Returns (last toucher, new toucher or -1,
    squared reach in m^2, number of own robots touching, whether an opponent touched).
    """
    opp_touch = False
    lt = last_toucher(st)
    new_lt = -1
    if lt >= 0 and lt != prev_lt:
        new_lt = lt
        if side_of(ph, lt) != side:
            opp_touch = True
    reach = ph.robot_radius + margin
    reach2 = reach * reach
    n_touching = 0
    for i in range(n):
        dx = mates[i, 0] - bx
        dy = mates[i, 1] - by
        if dx * dx + dy * dy < reach2 or new_lt == first + i:
            n_touching += 1
    if see:
        for j in range(n_o):
            dx = opps[j, 0] - bx
            dy = opps[j, 1] - by
            if dx * dx + dy * dy < reach2:
                opp_touch = True
    return lt, new_lt, reach2, n_touching, opp_touch


@njit(cache=True)
def apply_delayed_once(q, hists, size, heads, counts, n, sign, magnitude, alpha, toward):
    """The delayed reward of a goal over n robots' histories, each table entry once.

    hists int64[>=n, size], heads / counts int64[>=n]: the robots' ring buffers.  An entry
    that stands in several histories (the table is shared) gets ``alpha * sign * D / k``
    once, with k its smallest temporal distance over the robots (:func:`apply_delayed`
    would add it once per robot).  With ``toward``, the entry moves a step ``alpha / k``
    towards the goal's value instead: ``Q += alpha / k * (sign * D - Q)``, so repeated
    goals cannot push a value past +-D.  O((n * size)^2) per goal; allocation-free."""
    for i in range(n):
        for k in range(1, counts[i] + 1):
            entry = hists[i, (heads[i] - k) % size]
            dup = False
            for j in range(n):
                for k2 in range(1, counts[j] + 1):
                    if hists[j, (heads[j] - k2) % size] != entry:
                        continue
                    if k2 < k or (k2 == k and j < i):
                        dup = True
                    break  # an entry stands at most once in one history's latest-first scan
                if dup:
                    break
            if dup:
                continue
            if toward:
                q[entry] += alpha / k * (sign * magnitude - q[entry])
            else:
                q[entry] += alpha * sign * magnitude / k
