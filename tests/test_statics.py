"""Java static fields shared by both sides when a team plays itself (antsoccer.teams.statics).

``shared/spec/ladder/README.md``, "Static fields": every configure() runs in listing order,
West 1st..5th then East 1st..5th, so in a mirror game the East team's values win for both
teams.  DTeam's ``SIDE`` and JunTeamHeteroG's ``sideFlag`` are then +1 (East) on both sides.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from antsoccer.config import MatchConfig
from antsoccer.match import Game
from antsoccer.sim.world import World
from antsoccer.teams import dteam, junteamheterog
from antsoccer.teams.registry import get_team
from antsoccer.teams.statics import game_memories, shares_statics, side_memory

MIRRORED = [("dteam", dteam.I_SIDE), ("junteamheterog", junteamheterog.I_SIDE)]


@pytest.mark.parametrize(("name", "slot"), MIRRORED)
def test_a_mirror_game_gives_both_sides_easts_value(name, slot):
    spec = get_team(name)
    cfg = MatchConfig()
    (wf, wi), (ef, ei) = game_memories(cfg, [spec, spec], 5)
    assert wi[slot] == ei[slot] == 1  # East configured last: +1 for both
    # against another class each side keeps the sign its own configure() writes
    (_, wi2), (_, ei2) = game_memories(cfg, [spec, get_team("brian")], 5)
    (_, wi3), (_, ei3) = game_memories(cfg, [get_team("brian"), spec], 5)
    assert wi2[slot] == -1 and ei3[slot] == 1
    # the same through every entry point that builds one side's memory
    assert side_memory(spec, cfg, 0, 5, spec)[1][slot] == 1
    assert side_memory(spec, cfg, 0, 5, None)[1][slot] == -1
    assert Game(name, name, 5).mems[0][1][slot] == 1
    assert Game(name, "brian", 5).mems[0][1][slot] == -1


def test_only_the_declared_slots_are_shared_and_given_memories_are_not_written():
    spec = get_team("junteamheterog")
    cfg = MatchConfig()
    west = spec.make_memory(cfg, 0, 0)
    west[1][junteamheterog.I_ARMED + 2] = 1  # West's 3rd robot already armed
    east = spec.make_memory(cfg, 1, 0)
    before = west[1].copy()
    (_, wi), (_, ei) = game_memories(cfg, [spec, spec], 0, given=(west, east))
    assert wi[junteamheterog.I_SIDE] == 1
    assert wi[junteamheterog.I_ARMED + 2] == 1 and ei[junteamheterog.I_ARMED + 2] == 0
    assert np.array_equal(west[1], before)  # the caller's array is untouched
    assert np.array_equal(ei, east[1])  # East's own values, unchanged


def test_different_classes_share_nothing():
    d, j, b = get_team("dteam"), get_team("junteamheterog"), get_team("brian")
    assert shares_statics(d, d) and shares_statics(j, j)
    assert not shares_statics(d, j) and not shares_statics(d, b) and not shares_statics(b, b)
    assert not shares_statics(d, None)
    (_, wi), _ = game_memories(MatchConfig(), [d, j], 0)
    assert wi[dteam.I_SIDE] == -1


def test_dteam_west_goalie_uses_easts_side_in_a_mirror_game():
    # tick 0 of the standard kick-off: ball on the centre spot, the West goalie (player 0,
    # listed 5th) at (-1.2, 0), 0.17 m in front of its goal line
    w = World(seed=3)
    k = 4
    own = w.decide("dteam", 0)[k]
    mirror = w.decide("dteam", 0, opponent="dteam")[k]
    # SIDE = -1: the ball (x > 0 from me) is not "behind"; outside the box -> Go.t = pi
    assert own[0] == pytest.approx(math.pi, abs=1e-12) and own[1] == 1.0
    # SIDE = +1 (East's): the ball is "behind" it -> straight at the ball, bearing 0
    assert mirror[0] == pytest.approx(0.0, abs=1e-12) and mirror[1] == 1.0
    # East's team decides alike either way: its own value is the one that wins
    assert np.array_equal(w.decide("dteam", 1), w.decide("dteam", 1, opponent="dteam"))


def test_junteamheterog_west_center_uses_easts_point_in_a_mirror_game():
    w = World(seed=3)
    w.step()  # tick 1: the robot lists are sensed (empty at tick 0, when all dribble)
    k = 1  # West player 2, a center, at (-0.15, 0.5)
    own = w.decide("junteamheterog", 0)[k, 0]
    mirror = w.decide("junteamheterog", 0, opponent="junteamheterog")[k, 0]
    # sideFlag = +1: the centre point (+0.24, 0), got behind as seen from the East goal:
    # (0.24 - 0.108, 0) = (0.132, 0)
    want = math.atan2(0.0 - 0.5, 0.132 + 0.15) + 2 * math.pi
    assert mirror == pytest.approx(want, abs=1e-9)
    assert abs(own - want) > 0.1  # West's own point (-0.24, 0) is elsewhere
    assert np.array_equal(w.decide("junteamheterog", 1),
                          w.decide("junteamheterog", 1, opponent="junteamheterog"))


def test_a_mirror_game_plays_with_the_shared_statics():
    # the compiled game loop reads the memories Game built: a dteam mirror game is not the
    # game the two sides would play with their own signs
    cfg = MatchConfig().with_(rules=MatchConfig().rules.__class__(length_s=20.0))
    shared = Game("dteam", "dteam", 11, cfg)
    own = Game("dteam", "dteam", 11, cfg)
    own.mems[0] = get_team("dteam").make_memory(cfg, 0, 11)  # West's own -1
    assert shared.mems[0][1][dteam.I_SIDE] == 1 and own.mems[0][1][dteam.I_SIDE] == -1
    shared.run()
    own.run()
    assert not np.array_equal(shared.st.robots, own.st.robots)
