"""``antsoccer bench --breakdown``: the parts it times are the game's own work."""

from __future__ import annotations

import numpy as np
import pytest

from antsoccer import breakdown
from antsoccer.commands.bench import print_breakdown
from antsoccer.config import MatchConfig, RulesConfig
from antsoccer.match import Game

CFG = MatchConfig(rules=RulesConfig(length_s=20.0))


@pytest.fixture(scope="module")
def tape():
    # both teams keep memory from tick to tick (beliefs, obstacle lists)
    return breakdown.record("market", "aik", 3, CFG)


def test_the_tape_is_the_game(tape):
    g = Game("market", "aik", 3, CFG)
    g.run()
    assert tape.n == CFG.rules.n_ticks
    for a, b in zip(tape.game.st, g.st):
        np.testing.assert_array_equal(a, b)


def test_replayed_decisions_are_the_games_and_a_changed_one_is_seen(tape):
    assert breakdown.verify_decisions(tape, 0) == 0
    assert breakdown.verify_decisions(tape, 1) == 0
    after = tape.after.copy()
    try:
        tape.after[tape.n // 2, tape.game.ph.n_west + 1, 0] += 1e-9
        assert breakdown.verify_decisions(tape, 1) == 1
        assert breakdown.verify_decisions(tape, 0) == 0
    finally:
        tape.after[:] = after


def test_replayed_physics_ends_in_the_games_final_state(tape):
    st = breakdown.run_physics(tape)
    for a, b in zip(st, tape.game.st):
        np.testing.assert_array_equal(a, b)


def test_breakdown_rows_and_table(capsys):
    row = breakdown.measure_breakdown("brian", "gotoball", seed=1, repeats=2, cfg=CFG)
    assert row["mismatches"] == 0
    assert row["ticks"] == CFG.rules.n_ticks
    for key in ("game_us_per_tick", "physics_us_per_tick", "west_us_per_team_tick"):
        assert row[key] > 0.0, key
    # GoToBall's decision costs about as much as putting a state back, so on a loaded
    # machine the difference of two minima can be nil: never negative, never more than
    # the whole game.
    assert 0.0 <= row["east_us_per_team_tick"] < row["game_us_per_tick"]
    row["game_x_reference"] = row["physics_x_reference"] = 1.0
    teams = breakdown.team_costs([row])
    assert [t["team"] for t in teams] == sorted(["brian", "gotoball"], key=lambda n: -row[
        "west_us_per_team_tick" if n == "brian" else "east_us_per_team_tick"])
    for t in teams:
        t["x_reference"] = 1.0
    print_breakdown({"clock": "thread CPU time", "reference_us_per_tick": 1.0,
                     "cases": [row], "teams": teams})
    out = capsys.readouterr().out
    assert "brian vs gotoball" in out and "dearest in" in out


def test_every_team_with_robots_gets_a_case():
    cases = breakdown.breakdown_cases([("gotoball", "gotoball")])
    teams = {n for c in cases for n in c}
    assert {"basic", "brian", "schema", "aik", "market", "null", "braitenberg"} <= teams
    assert "empty" not in teams
