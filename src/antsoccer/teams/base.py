"""The team API for users: a plain Python class that turns its view into commands.

A team sees the world only through a :class:`TeamView` (the original's sensors, for all
its robots at once) and answers with a heading (rad), a speed (fraction of top speed,
0..1) and a kick flag per robot, every tick::

    import numpy as np
    from antsoccer import Team

    class Chasers(Team):
        name = "chasers"

        def decide(self, view):
            heading = np.arctan2(view.ball[:, 1], view.ball[:, 0])
            return heading, np.ones(view.n), view.can_kick

Set ``mirrored = True`` on the class to receive views in the team's own frame (it always
attacks +x) and to command headings in that frame too.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numba import njit

from antsoccer.sim import sensing
from antsoccer.sim.state import I_TICK


@dataclass(frozen=True)
class TeamView:
    """One team's sensors for one tick; arrays are indexed by the team's robots (scene order).

    side: "west" or "east"; n: robots in the team; time_ms: simulation time (ms);
    just_scored: +1 on the tick after this team scored, -1 after it conceded, else 0;
    player: int64[n] player numbers (0 is the robot on the goal spot);
    position: float64[n, 2] own global position (m); heading: float64[n] actual heading (rad);
    ball, our_goal, their_goal: float64[n, 2] vectors from each robot to them (m);
    teammates: float64[n, n-1, 2] vectors to each other teammate's nearest surface point;
    opponents: float64[n, m, 2] likewise for the opponents (both empty at time 0:
    n_teammates / n_opponents give the counts); can_kick: bool[n];
    mirrored: True when the view is in the team's own frame (attacking +x).
    """

    side: str
    n: int
    time_ms: int
    just_scored: int
    player: np.ndarray
    position: np.ndarray
    heading: np.ndarray
    ball: np.ndarray
    our_goal: np.ndarray
    their_goal: np.ndarray
    teammates: np.ndarray
    n_teammates: int
    opponents: np.ndarray
    n_opponents: int
    can_kick: np.ndarray
    mirrored: bool = False

    def in_own_frame(self) -> TeamView:
        """The same view rotated by pi for East (so that the team attacks +x)."""
        if self.side == "west" or self.mirrored:
            return replace(self, mirrored=True)
        return replace(
            self,
            position=-self.position,
            heading=np.mod(self.heading + np.pi, 2 * np.pi),
            ball=-self.ball,
            our_goal=-self.our_goal,
            their_goal=-self.their_goal,
            teammates=-self.teammates,
            opponents=-self.opponents,
            mirrored=True,
        )


class Team:
    """Base class for teams written in Python (the slow path: one call per tick).

    Override :meth:`decide`; optionally :meth:`reset` (called before every game).
    """

    name = "python-team"
    mirrored = False  #: receive views (and command headings) in the team's own frame

    def reset(self, side: str, n: int, seed: int) -> None:
        """Called before each game with the team's side, its size and the game seed."""

    def decide(self, view: TeamView):
        """Return (heading float[n] rad, speed float[n] in [0, 1], kick bool[n])."""
        raise NotImplementedError


@njit(cache=True)
def _fill_view(st, ph, side, pos, hdg, ball, og, tg, mates, opps, ck, mbuf, obuf):
    first, stop = sensing.team_range(ph, side)
    n_m = 0
    n_o = 0
    for i in range(stop - first):
        k = first + i
        pos[i, 0], pos[i, 1] = sensing.position(st, k)
        hdg[i] = sensing.heading(st, k)
        b = sensing.ego_ball(st, k)
        ball[i, 0], ball[i, 1] = b[0], b[1]
        g = sensing.ego_our_goal(st, ph, k)
        og[i, 0], og[i, 1] = g[0], g[1]
        g = sensing.ego_their_goal(st, ph, k)
        tg[i, 0], tg[i, 1] = g[0], g[1]
        n_m, n_o = sensing.sense_robots(st, ph, k, mbuf, obuf)
        for j in range(n_m):
            mates[i, j, 0], mates[i, j, 1] = mbuf[j, 0], mbuf[j, 1]
        for j in range(n_o):
            opps[i, j, 0], opps[i, j, 1] = obuf[j, 0], obuf[j, 1]
        ck[i] = sensing.can_kick(st, ph, k)
    return n_m, n_o


def build_view(st, ph, side: int, players: np.ndarray) -> TeamView:
    """The TeamView of `side` (0 West, 1 East) for the current state."""
    n = ph.n_west if side == 0 else ph.n_east
    m = ph.n_east if side == 0 else ph.n_west
    total = ph.n_west + ph.n_east
    pos = np.zeros((n, 2))
    hdg = np.zeros(n)
    ball = np.zeros((n, 2))
    og = np.zeros((n, 2))
    tg = np.zeros((n, 2))
    mates = np.zeros((n, max(n - 1, 0), 2))
    opps = np.zeros((n, m, 2))
    ck = np.zeros(n, np.bool_)
    mbuf = np.zeros((max(total, 1), 4))
    obuf = np.zeros((max(total, 1), 4))
    n_m, n_o = _fill_view(st, ph, side, pos, hdg, ball, og, tg, mates, opps, ck, mbuf, obuf)
    first = 0 if side == 0 else ph.n_west
    js = int(sensing.just_scored(st, ph, first)) if n else 0
    return TeamView(
        side="west" if side == 0 else "east",
        n=n,
        time_ms=int(round(int(st.ints[I_TICK]) * ph.dt * 1000)),
        just_scored=js,
        player=players[first : first + n].copy(),
        position=pos,
        heading=hdg,
        ball=ball,
        our_goal=og,
        their_goal=tg,
        teammates=mates[:, :n_m] if n else mates,
        n_teammates=n_m,
        opponents=opps[:, :n_o] if n else opps,
        n_opponents=n_o,
        can_kick=ck,
    )
