"""Team names used by every command: short, case-insensitive, original class names as aliases."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from antsoccer.errors import UnknownTeamError
from antsoccer.teams import (
    aik,
    braitenberg,
    daveheterog,
    dispatch,
    dooghomog,
    dteam,
    femmebotsheterog,
    junteamheterog,
    kechze,
    market,
    permhomog,
    schema_demo,
    schemanewhetero,
)
from antsoccer.teams.statics import Statics


def no_memory(cfg, side: int, seed: int):
    """Teams without memory get empty arrays."""
    return np.zeros(1), np.zeros(1, np.int64)


@dataclass(frozen=True)
class TeamSpec:
    """A registered team.

    name: registry name; aliases: other accepted names (original class names);
    team_id: compiled kernel id (see :mod:`antsoccer.teams.dispatch`), or -1 for a Python team;
    robots: forced team size (the empty field has 0), or None for the match's size;
    make_memory: (cfg, side, seed) -> (float64[:], int64[:]) the team's memory for one game;
    python_class: the :class:`~antsoccer.teams.base.Team` subclass of a Python team;
    statics: the memory slots that hold Java static fields, which both sides share when
    the team plays itself (:mod:`antsoccer.teams.statics`), or None.
    """

    name: str
    description: str
    team_id: int = -1
    aliases: tuple[str, ...] = ()
    robots: int | None = None
    make_memory: Callable = no_memory
    python_class: type | None = None
    statics: Statics | None = None


_REGISTRY: dict[str, TeamSpec] = {}
_ALIASES: dict[str, str] = {}


def register(spec: TeamSpec) -> TeamSpec:
    for key in (spec.name, *spec.aliases):
        _ALIASES[key.lower()] = spec.name
    _REGISTRY[spec.name] = spec
    return spec


def register_python_team(cls: type, name: str | None = None, description: str = "") -> TeamSpec:
    """Make a :class:`~antsoccer.teams.base.Team` subclass playable by name."""
    name = (name or cls.name).lower()
    return register(TeamSpec(name=name, description=description or (cls.__doc__ or name).strip(),
                             python_class=cls))


def get_team(name: str) -> TeamSpec:
    key = str(name).strip().lower()
    if key not in _ALIASES and key:  # perhaps an installed package's team (entry point)
        from antsoccer.teams.user import load_entry_point_teams

        load_entry_point_teams(only=key)
    if key not in _ALIASES:
        raise UnknownTeamError(
            f"unknown team {name!r}; known teams: {', '.join(sorted(_REGISTRY))} (a team of "
            "your own: --team-module FILE.py:Class, or a package's 'antsoccer.teams' entry "
            "point)"
        )
    return _REGISTRY[_ALIASES[key]]


def team_names() -> list[str]:
    return sorted(_REGISTRY)


def all_teams() -> list[TeamSpec]:
    """Every team: built-in, registered, and those of installed packages (entry points)."""
    from antsoccer.teams.user import load_entry_point_teams

    load_entry_point_teams()
    return [_REGISTRY[n] for n in team_names()]


register(TeamSpec("empty", "no robots at all: the paper's first training stage",
                  dispatch.EMPTY, aliases=("emptyfield", "none"), robots=0))
register(TeamSpec("null", "NullTeam: five robots that never move (the paper's second stage)",
                  dispatch.NULL, aliases=("nullteam",)))
register(TeamSpec("gotoball", "GoToBall: everyone drives at the ball and kicks when it can",
                  dispatch.GOTOBALL, aliases=("gotoballteam",)))
register(TeamSpec("basic", "BasicTeam: role spots round the ball, a goalie, kicks whenever it can",
                  dispatch.BASIC, aliases=("basicteam",)))
register(TeamSpec("schema", "SchemaDemo: Clay motor schemas (get behind the ball, avoid teammates)",
                  dispatch.SCHEMA, aliases=("schemademo",),
                  make_memory=schema_demo.make_memory))
register(TeamSpec("brian", "BrianTeam: homogeneous dribblers that shoot from near (+-0.685, 0)",
                  dispatch.BRIAN, aliases=("brianteam",)))
register(TeamSpec("aik", "AIKHomoG: attackers with free-direction aiming, force-field supporters",
                  dispatch.AIK, aliases=("aikhomog",), make_memory=aik.make_memory))
register(TeamSpec("braitenberg", "the paper's learning team, trained: the packaged table "
                  "(default curriculum), frozen and greedy", dispatch.BRAITENBERG,
                  aliases=("braitenbergteam", "learner", "trained"),
                  make_memory=braitenberg.make_memory))
register(TeamSpec("braitenberg-fresh", "the paper's learning team from a fresh uniform table, "
                  "learning online within each game", dispatch.BRAITENBERG,
                  aliases=("fresh",), make_memory=braitenberg.make_fresh_memory))
register(TeamSpec("market", "MarketTeam: market-driven roles (attacker, defender, two "
                  "supporters, goalie) on GA-tuned force fields", dispatch.MARKET,
                  aliases=("marketteam",), make_memory=market.make_memory))
register(TeamSpec("kechze", "Kechze: BrianTeam-style go-behind-the-ball, a goalie on a "
                  "predicted ball, a goalie-blocker player 4", dispatch.KECHZE,
                  make_memory=kechze.make_memory))
register(TeamSpec("mattihetero", "MattiHetero: the closest go round the ball, goalie and "
                  "wings by number, kicks when a shot evaluator likes the current heading",
                  dispatch.MATTIHETERO))
register(TeamSpec("brispec", "BriSpec: BrianTeam with a goal-line goalie (player 0) and a "
                  "centre-spot forward (player 1)", dispatch.BRISPEC))
register(TeamSpec("cdteamhetero", "CDTeamHetero: BasicTeam plus a closest-to-ball test; the "
                  "others on arcs round a point behind the own goal", dispatch.CDTEAMHETERO))
register(TeamSpec("commteam", "CommTeam: BasicTeam plus a message demo (player 3 tells "
                  "player 2 it can kick; nothing reads it)", dispatch.COMMTEAM))
register(TeamSpec("sibheterog", "SibHeteroG: BasicTeam derivative: goal-line goalie, cherry "
                  "picker, two wings, lead forward", dispatch.SIBHETEROG))
register(TeamSpec("dooghomog", "DoogHomoG: attack / goalie / goon roles from two closest-to "
                  "tests; a random heading when stuck over 50 ticks", dispatch.DOOGHOMOG,
                  make_memory=dooghomog.make_memory))
register(TeamSpec("doogheterog", "DoogHeteroG: DoogHomoG with a goalie-harassing player 4 "
                  "(Tocchet) and a stuck limit of 100 ticks", dispatch.DOOGHETEROG,
                  make_memory=dooghomog.make_memory))
register(TeamSpec("daveheterog", "DaveHeteroG: offender, goalie and three markers from a "
                  "greedy allocation; unemployed markers drive in a random direction",
                  dispatch.DAVEHETEROG, make_memory=daveheterog.make_memory))
register(TeamSpec("loneforwardteamhomog", "LoneForwardTeamHomoG: the robot nearest the ball "
                  "(5 % handicap) attacks alone; the rest defend on their goal line",
                  dispatch.LONEFORWARDTEAMHOMOG))
register(TeamSpec("permhomog", "PermHomoG: five tactical spots round the ball, assigned by "
                  "trying all 120 permutations (each robot its own)", dispatch.PERMHOMOG,
                  make_memory=permhomog.make_memory))
register(TeamSpec("femmebotsheterog", "FemmeBotsHeteroG: fixed roles (goalkeeper, defender, "
                  "centre, two attackers at fixed posts) steering one persistent vector each",
                  dispatch.FEMMEBOTSHETEROG, make_memory=femmebotsheterog.make_memory))
register(TeamSpec("dteam", "DTeam: fixed roles (goalie, backup, goalie-marker, driver, centre) "
                  "with get-behind approaches and reflexive avoidance", dispatch.DTEAM,
                  make_memory=dteam.make_memory, statics=dteam.STATICS))
register(TeamSpec("junteamheterog", "JunTeamHeteroG: a stopper on the opposing keeper, two "
                  "centres, two dribblers; a one-way kick latch per robot",
                  dispatch.JUNTEAMHETEROG, make_memory=junteamheterog.make_memory,
                  statics=junteamheterog.STATICS))
register(TeamSpec("schemanewhetero", "SchemaNewHetero: SchemaDemo with a 3-bit state (behind, "
                  "closest, ball inside me) and a goalie; dribbles downfield in state 7",
                  dispatch.SCHEMANEWHETERO, make_memory=schemanewhetero.make_memory))
