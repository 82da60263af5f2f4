"""Configuration validation: bad values are refused with messages naming them."""

from __future__ import annotations

import pytest

from antsoccer.config import FieldConfig, MatchConfig, RulesConfig
from antsoccer.errors import ConfigError, UnknownTeamError
from antsoccer.teams.registry import get_team


def test_defaults_are_the_original_world():
    c = MatchConfig()
    assert (c.field.half_length, c.field.half_width, c.field.goal_half_width) == (1.37, 0.7625,
                                                                                 0.25)
    assert (c.field.corner_x, c.field.corner_y) == (2.047, 1.4396)
    assert c.rules.length_s == 120 and c.rules.n_ticks == 2401
    assert MatchConfig(rules=RulesConfig(length_s=600)).rules.n_ticks == 12001


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"west_size": 12}, "west_size must be an integer in 0..11"),
    ({"east_size": -1}, "east_size must be an integer in 0..11"),
    ({"profile": "arcade"}, "unknown physics profile 'arcade'"),
    ({"rules": RulesConfig(length_s=0)}, "rules.length_s must be a positive number"),
    ({"field": FieldConfig(half_length=0.3, half_width=0.3)}, "field too small"),
    ({"field": FieldConfig(goal_half_width=0.9)}, "goal_half_width"),
])
def test_invalid_configs(kwargs, message):
    with pytest.raises(ConfigError, match=message):
        MatchConfig(**kwargs)


def test_from_dict_rejects_unknown_keys():
    with pytest.raises(ConfigError, match="unknown match config keys: colour"):
        MatchConfig.from_dict({"colour": "red"})
    with pytest.raises(ConfigError, match="unknown field config keys: depth"):
        MatchConfig.from_dict({"field": {"depth": 1}})
    assert MatchConfig.from_dict(MatchConfig().to_dict()) == MatchConfig()


@pytest.mark.parametrize("size", range(1, 12))
def test_every_team_size_fits_the_standard_field(size):
    MatchConfig(west_size=size, east_size=size)


def test_team_names_are_case_insensitive_with_aliases():
    assert get_team("GoToBall").name == get_team("gotoballteam").name == "gotoball"
    assert get_team("NullTeam").name == "null"
    with pytest.raises(UnknownTeamError, match="known teams"):
        get_team("nope")
