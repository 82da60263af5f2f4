"""The fifteen ladder teams against the thirty original games of ``shared/data/teambots/ladder``:
every logged decision reproduced (heading, speed, kick; both sides) and every closed-loop game
ending on the logged score with no divergent tick."""

from __future__ import annotations

import pytest
from conftest import TEAMBOTS, load_log

from antsoccer.teams.registry import get_team

LADDER = TEAMBOTS / "ladder"
N_TICKS = 12001

#: (class name, seed of the game against BrianTeam, its score, seed against SchemaDemo, score),
#: as listed in ``shared/data/teambots/ladder/README.md``
TEAMS = [
    ("BriSpec", 100, (1, 1), 200, (2, 3)),
    ("CDTeamHetero", 101, (4, 10), 201, (1, 2)),
    ("CommTeam", 102, (1, 1), 202, (15, 2)),
    ("DTeam", 103, (12, 0), 203, (0, 2)),
    ("DaveHeteroG", 104, (3, 1), 204, (2, 1)),
    ("DoogHeteroG", 105, (31, 1), 205, (1, 6)),
    ("DoogHomoG", 106, (23, 3), 206, (5, 4)),
    ("FemmeBotsHeteroG", 107, (10, 4), 207, (3, 3)),
    ("JunTeamHeteroG", 108, (9, 8), 208, (16, 0)),
    ("Kechze", 109, (27, 0), 209, (3, 3)),
    ("LoneForwardTeamHomoG", 110, (25, 2), 210, (2, 3)),
    ("MattiHetero", 111, (13, 0), 211, (0, 7)),
    ("PermHomoG", 112, (5, 1), 212, (0, 0)),
    ("SchemaNewHetero", 113, (4, 3), 213, (4, 3)),
    ("SibHeteroG", 114, (17, 0), 214, (1, 5)),
]
#: (log stem, seed, West, East, logged final score W-E): each team West against BrianTeam and
#: East against SchemaDemo
GAMES = [g for team, s1, sc1, s2, sc2 in TEAMS
         for g in ((f"g_{team}_BrianTeam", s1, team, "BrianTeam", sc1),
                   (f"g_SchemaDemo_{team}", s2, "SchemaDemo", team, sc2))]
IDS = [g[0] for g in GAMES]

def load(stem):
    return load_log(stem, LADDER)


@pytest.mark.parametrize(("team", "s1", "sc1", "s2", "sc2"), TEAMS, ids=[t[0] for t in TEAMS])
def test_registry_names_are_the_class_names(team, s1, sc1, s2, sc2):
    spec = get_team(team)
    assert spec.name == team.lower()
    assert get_team(team.lower()) is spec
    assert spec.team_id >= 9  # compiled, like the other classic teams


@pytest.mark.parametrize(("stem", "seed", "west", "east", "score"), GAMES, ids=IDS)
def test_every_logged_decision_is_reproduced(stem, seed, west, east, score):
    from antsoccer.verify import replay_decisions

    rep = replay_decisions(load(stem), seed, west, east)
    assert rep.ticks_compared == N_TICKS
    assert rep.first_divergent_tick is None
    for side in ("west", "east"):
        assert rep.by_side[side] == {"heading": 0, "speed": 0, "kick": 0}, (
            f"{side} in {stem}: first mismatches {rep.examples}")


@pytest.mark.parametrize(("stem", "seed", "west", "east", "score"), GAMES, ids=IDS)
def test_closed_loop_game_follows_the_log(stem, seed, west, east, score):
    from antsoccer.verify import replay_closed_loop

    rep = replay_closed_loop(load(stem), seed, west, east)
    assert rep.ticks_compared == N_TICKS
    assert rep.final_score == list(score) == rep.logged_final_score
    assert rep.first_divergent_tick is None
    assert rep.kick_mismatches == 0
