"""A reproduce run records games the viewer opens, and evaluates the table frozen: recording
never changes a game, the frozen unit starts from the right table on its own seeds, and a
resumed run ends with the same rows and recordings."""

from __future__ import annotations

import json

import numpy as np
import pytest

from antsoccer.experiments.curriculum import UnitSpec, play_chunk
from antsoccer.experiments.runner import LocalExecutor, run_units
from antsoccer.experiments.store import RESULT_COLUMNS, ResultsStore
from antsoccer.learning.config import LearnerConfig
from antsoccer.recording import Recording

PLAIN = UnitSpec(stages=(("empty", 3), ("null", 3)), length_s=20.0)
RECORDED = UnitSpec(stages=PLAIN.stages, length_s=20.0, record=True)
GREEDY = LearnerConfig().with_params(["K=0"]).to_dict()
FROZEN = UnitSpec(stages=(("null", 3),), length_s=20.0, learner=GREEDY, freeze=True,
                  seed_offset=10**6, start_from=("paper", 0), record=True)


def result_key(rows):
    return [tuple(json.dumps(r[c]) for c in RESULT_COLUMNS) for r in rows]


def test_recording_does_not_change_the_games():
    plain, ck_plain, _ = play_chunk("paper", 0, PLAIN.to_dict(), None, 6)
    rec_rows, ck_rec, extras = play_chunk("paper", 0, RECORDED.to_dict(), None, 6)
    assert result_key(rec_rows) == result_key(plain)
    assert np.array_equal(ck_rec.q, ck_plain.q) and ck_rec.games_played == 6
    assert [(s, g) for s, g, _ in extras.recordings] == [(0, 0), (0, 2), (1, 0), (1, 2)]
    for (_, _, rec), row in zip(extras.recordings, [rec_rows[i] for i in (0, 2, 3, 5)]):
        assert rec.table is not None and rec.table.shape[0] == rec.n_ticks
        assert rec.meta["final_score"] == [row["own_goals"], row["opp_goals"]]
    assert extras.recordings[-1][2].table.shape[1:] == (ck_rec.q.shape[0], 5)


def test_plain_unit_dict_is_unchanged_by_the_optional_fields():
    assert set(PLAIN.to_dict()) == {"stages", "length_s", "learner", "side"}
    assert UnitSpec.from_dict(FROZEN.to_dict()) == FROZEN


def run(path, units, on_progress=None):
    cfg = {"kind": "test", "units": [[c, s, u.to_dict()] for c, s, u in units]}
    with ResultsStore(path / "results.sqlite", cfg) as st:
        run_units(st, units, LocalExecutor(2), on_progress=on_progress)


UNITS = [("frozen/null", s, FROZEN) for s in range(2)] + [("paper", s, RECORDED)
                                                          for s in range(2)]


@pytest.fixture(scope="module")
def whole(tmp_path_factory):
    path = tmp_path_factory.mktemp("whole")
    run(path, UNITS)  # the frozen units come first: they must wait for their table
    return path


def test_frozen_unit_plays_the_stage_table_on_its_own_seeds(whole):
    with ResultsStore.open_existing(whole) as st:
        for seed in range(2):
            rows = st.games("frozen/null")
            mine = [r for r in rows if r["seed"] == seed]
            assert [r["game_seed"] for r in mine] == [10**6 + i for i in range(3)]
            table = st.stage_table("paper", seed, 0)
            assert np.array_equal(st.checkpoint("frozen/null", seed).q, table.q)
            assert not np.array_equal(table.q, st.checkpoint("paper", seed).q)
            assert st.unit_status("frozen/null", seed) == "done"


def test_recordings_are_in_the_run_directory_and_the_viewer_lists_them(whole):
    from antsoccer.viewer.server import ViewApp

    names = sorted(p.relative_to(whole).as_posix() for p in whole.rglob("*.npz"))
    assert "recordings/paper/seed0/s0-empty-game001.npz" in names
    assert "recordings/paper/seed1/s1-null-game003.npz" in names
    assert "recordings/frozen/null/seed0/s0-null-game003.npz" in names
    assert len(names) == 2 * 4 + 2 * 2
    app = ViewApp(whole)
    assert sorted(e["name"] for e in app.entries) == names
    i = [e["name"] for e in app.entries].index("recordings/paper/seed0/s1-null-game001.npz")
    status, body = app.recording_json(i)
    payload = json.loads(body)
    assert status == 200 and payload["table"] is not None
    assert payload["meta"]["team_info"][0]["kind"] == "braitenberg"


def test_interrupted_run_resumes_to_the_same_rows_and_recordings(whole, tmp_path):
    calls = []

    def stop(combo, seed, rows):
        calls.append(1)
        if len(calls) == 5:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run(tmp_path, UNITS, on_progress=stop)
    run(tmp_path, UNITS)
    with ResultsStore.open_existing(tmp_path) as a, ResultsStore.open_existing(whole) as b:
        assert result_key(a.games()) == result_key(b.games())
        ra, rb = a.recordings(), b.recordings()
        assert [p.relative_to(tmp_path) for p in ra] == [p.relative_to(whole) for p in rb]
        for pa, pb in zip(ra, rb):
            x, y = Recording.load(pa), Recording.load(pb)
            assert np.array_equal(x.robots, y.robots) and np.array_equal(x.table, y.table)


def test_recordings_are_listed_in_natural_order(tmp_path):
    from antsoccer.viewer.sample import synthetic_recording
    from antsoccer.viewer.server import ViewApp

    rec = synthetic_recording(seconds=1.0)
    for seed in (10, 2, 1):
        for game in (10, 9):
            rec.save(tmp_path / "recordings" / f"seed{seed}" / f"game{game}.npz")
    names = [e["name"] for e in ViewApp(tmp_path).entries]
    assert names == [f"recordings/seed{s}/game{g}.npz" for s in (1, 2, 10) for g in (9, 10)]
