"""The game loop compiled per team pair: the same games as the dispatcher's own call."""

from __future__ import annotations

import numpy as np

from antsoccer import match
from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.match import Game


def _args(g: Game):
    (wf, wi), (ef, ei) = g.mems
    return (g.st, g.ph, g.spots, g._team_id(0), g._team_id(1), wf, wi, ef, ei, g.aux,
            g.mates, g.opps, g.goals)


def test_specialised_loop_plays_the_dispatchers_game():
    cfg = MatchConfig(rules=RulesConfig(length_s=30.0))
    for west, east in (("brian", "schema"), ("gotoball", "market")):
        a, b = Game(west, east, 7, cfg), Game(west, east, 7, cfg)
        goals_a = match.run_game(*_args(a))  # numba's own dispatch of the literal ids
        goals_b = match.game_loop(*_args(b))  # the cached specialisation
        assert goals_a == goals_b
        np.testing.assert_array_equal(a.st.robots, b.st.robots)
        np.testing.assert_array_equal(a.st.ball, b.st.ball)
        np.testing.assert_array_equal(a.st.ints, b.st.ints)


def test_one_entry_per_pair_and_argument_types():
    cfg = MatchConfig(rules=RulesConfig(length_s=5.0))
    for _ in range(3):
        Game("null", "gotoball", 1, cfg).run()
    g = Game("null", "gotoball", 1, cfg)
    pairs = [key[3:5] for key in match.game_loop.entries]
    assert pairs.count((g._team_id(0), g._team_id(1))) == 1


def test_type_keys_tell_apart_what_numba_types_tell_apart():
    from numba import typeof

    from antsoccer.specialise import type_key

    a = np.zeros((3, 4))
    variants = [a, a.astype(np.float32), np.asfortranarray(a), a[:, ::2], a[0],
                a.astype(np.int64)]
    ro = np.zeros((3, 4))
    ro.flags.writeable = False
    variants.append(ro)
    keys = [type_key(v) for v in variants]
    assert len(set(keys)) == len(keys)
    assert len({typeof(v) for v in variants}) == len(variants)
    assert type_key(np.ones((3, 4))) == type_key(a)
    assert type_key(a[1]) == type_key(np.zeros(4)) and typeof(a[1]) == typeof(np.zeros(4))
    g1, g2 = Game("brian", "schema", 1), Game("market", "aik", 2)
    assert type_key(g1.st) == type_key(g2.st) and type_key(g1.ph) == type_key(g2.ph)
    assert type_key((1, 2.0)) != type_key((1.0, 2))


def test_a_second_game_reuses_the_entry_without_retyping(monkeypatch):
    cfg = MatchConfig(rules=RulesConfig(length_s=2.0))
    Game("basic", "null", 1, cfg).run()
    n = len(match.game_loop.entries)
    import antsoccer.specialise as sp

    def no_typeof(*a):
        raise AssertionError("typeof called for a known argument layout")

    monkeypatch.setattr(sp, "typeof", no_typeof)
    r1 = Game("basic", "null", 2, cfg).run()
    assert len(match.game_loop.entries) == n
    monkeypatch.undo()
    assert r1.west_goals >= 0


def test_python_stepped_decisions_compile_each_team_alone():
    """Loops stepped from Python (the recorder, LiveGame, World.decide) call each built-in
    team's kernel compiled for its id (the game loops' variant), never the dispatcher
    over every team with a run-time id."""
    from antsoccer.live import record_game
    from antsoccer.teams.dispatch import BRIAN, SCHEMA, team_decision

    cfg = MatchConfig(rules=RulesConfig(length_s=2.0))
    rec = record_game("brian", "schema", 1, cfg, with_table=False)
    ids = {key[0] for key in team_decision.entries}
    assert {BRIAN, SCHEMA} <= ids
    assert all(isinstance(i, int) for i in ids)  # literal ids, not a numba type
    played = Game("brian", "schema", 1, cfg).run(record=True).recording
    np.testing.assert_array_equal(rec.robots, played.robots)


ONE_TEAM = """
import numpy as np
from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.match import Game
from antsoccer.teams import aik, basic, braitenberg, brian, gotoball, market, null, schema_demo

played = Game("gotoball", "gotoball", 3, MatchConfig(rules=RulesConfig(length_s=1.0))).run()
print("compiled:", sorted(m.__name__ for m in (aik, basic, braitenberg, brian, gotoball,
                                               market, null, schema_demo)
                          if m.decide.signatures))
from antsoccer.teams.dispatch import _INLINED, GOTOBALL
print("standalone:", len(_INLINED[GOTOBALL].signatures))  # 0: compiled into the loop only
print("aik helpers:", len(aik.decide_one.signatures) + len(aik.team_centres.signatures))
"""


def test_a_team_ids_loop_types_that_teams_kernel_alone_inlined(tmp_path):
    """A game loop of GoToBall v GoToBall, compiled from nothing, holds GoToBall's kernel
    inlined (its dispatcher never compiles) and types no other team's code (numba's branch
    pruning cannot drop ``tid == CONST`` branches: each loop would type all nine teams)."""
    import os
    import subprocess
    import sys

    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path))
    out = subprocess.run([sys.executable, "-c", ONE_TEAM], env=env, capture_output=True,
                         text=True, timeout=900)
    assert out.returncode == 0, out.stderr
    assert "compiled: []" in out.stdout
    assert "aik helpers: 0" in out.stdout
    assert "standalone: 0" in out.stdout


def test_a_run_time_team_id_runs_that_teams_kernel():
    """decide_team with a run-time id (as the environments call it) runs the kernel of
    that id, for every built-in team, and nothing for EMPTY."""
    from antsoccer.sim.world import World
    from antsoccer.teams.dispatch import _KERNELS, EMPTY, decide_team
    from antsoccer.teams.registry import all_teams, no_memory

    memories = {s.team_id: s.make_memory for s in all_teams() if s.team_id >= 0}
    for tid in (*sorted(_KERNELS), EMPTY):
        out = []
        for run_time in (True, False):
            w = World(MatchConfig(), 5)
            w.st.commands[:] = -1.0
            f, i = memories.get(tid, no_memory)(w.cfg, 0, 5)
            args = (w.st, w.ph, 0, f, i, np.zeros((10, 2), np.int64), np.zeros((10, 4)),
                    np.zeros((10, 4)))
            if run_time:
                decide_team(np.int64(tid), *args)
            elif tid in _KERNELS:
                _KERNELS[tid](*args)
            out.append(w.st.commands.copy())
        assert out[0].tobytes() == out[1].tobytes(), tid
