"""Playing the learning team's games from Python: one game, counted, of a LearningTeam.

It lives above :mod:`antsoccer.match` (which it drives) so that nothing under
``antsoccer.teams`` imports the match module.
"""

from __future__ import annotations

from antsoccer.errors import ConfigError
from antsoccer.match import Game, GameResult
from antsoccer.teams.braitenberg import LearningTeam

SIDES = ("west", "east")


def play_game(team: LearningTeam, opponent: str = "empty", seed: int = 0,
              side: str = "west", config=None, record: bool = False) -> GameResult:
    """Play one game of ``team`` (on ``side``) against ``opponent`` (a registry name), with
    the MatchConfig ``config`` (None: the default); the game counts towards
    ``team.games_played`` unless the team is frozen or forced.  Returns the GameResult."""
    if side not in SIDES:
        raise ConfigError(f"side must be 'west' or 'east', got {side!r}")
    s = SIDES.index(side)
    teams = ("braitenberg", opponent) if s == 0 else (opponent, "braitenberg")
    mems = [None, None]
    mems[s] = team.memory(None, s, seed)
    result = Game(teams[0], teams[1], seed, config, memories=tuple(mems)).run(record=record)
    team.game_done()
    return result
