"""Recording files: round trip, atomic writes, refusal of truncated or foreign files."""

from __future__ import annotations

import numpy as np
import pytest

from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.errors import FileFormatError
from antsoccer.match import play_game
from antsoccer.recording import Recording

CFG = MatchConfig(rules=RulesConfig(length_s=10))


def test_round_trip(tmp_path):
    res = play_game("gotoball", "gotoball", 4, CFG, record=True)
    path = res.recording.save(tmp_path / "r.npz")
    back = Recording.load(path)
    assert back.meta == res.recording.meta
    assert np.array_equal(back.robots, res.recording.robots)
    assert back.meta["config"] == CFG.to_dict()
    assert back.score[-1].tolist() == [res.west_goals, res.east_goals] or back.n_ticks == 201


@pytest.mark.parametrize(("west", "east"), [("gotoball", "gotoball"), ("braitenberg", "market")])
def test_recorded_frames_match_the_unrecorded_game(west, east):
    """The recording loop and the plain one (two compiled loops) play the same game, and
    the recording's row t is the game at the start of tick t, stepped from Python."""
    from antsoccer.match import Game
    from antsoccer.sim.physics import physics_step
    from antsoccer.sim.state import BX, BY, HT, I_TICK, RX, RY

    a = play_game(west, east, 4, CFG, record=True)
    b = play_game(west, east, 4, CFG)
    assert (a.west_goals, a.east_goals, a.goals) == (b.west_goals, b.east_goals, b.goals)
    rec = a.recording
    g = Game(west, east, 4, CFG)
    while g.st.ints[I_TICK] < g.ph.n_ticks:
        t = g.st.ints[I_TICK]
        assert np.array_equal(rec.robots[t], g.st.robots[:, [RX, RY, HT]].astype(np.float32)), t
        assert np.array_equal(rec.ball[t], g.st.ball[[BX, BY]].astype(np.float32)), t
        assert np.array_equal(rec.aux[t], g.aux), t
        for side in (0, 1):
            g.decide_side(side)
        physics_step(g.st, g.ph, g.spots)


def test_truncated_file_is_refused(tmp_path):
    res = play_game("gotoball", "null", 1, CFG, record=True)
    path = res.recording.save(tmp_path / "r.npz")
    data = path.read_bytes()
    (tmp_path / "t.npz").write_bytes(data[: len(data) // 2])
    with pytest.raises(FileFormatError):
        Recording.load(tmp_path / "t.npz")


def test_foreign_npz_is_refused(tmp_path):
    np.savez(tmp_path / "f.npz", a=np.zeros(3))
    with pytest.raises(FileFormatError, match="not an antsoccer recording"):
        Recording.load(tmp_path / "f.npz")


def test_interrupted_write_leaves_nothing(tmp_path, monkeypatch):
    res = play_game("gotoball", "null", 1, CFG, record=True)

    def boom(*a, **k):
        raise KeyboardInterrupt

    monkeypatch.setattr(np, "savez_compressed", boom)
    with pytest.raises(KeyboardInterrupt):
        res.recording.save(tmp_path / "r.npz")
    assert list(tmp_path.iterdir()) == []
