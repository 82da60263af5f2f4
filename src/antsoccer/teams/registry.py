"""Team names used by every command: short, case-insensitive, original class names as aliases.

Also the teams of installed packages (entry points of the group ``antsoccer.teams``, see
:mod:`antsoccer.teams.user`), loaded the first time a name is not found among the
built-in teams: they are registered here, so the registry needs no module above it.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from antsoccer.errors import ConfigError, UnknownTeamError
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
        load_entry_point_teams(only=key)
    if key not in _ALIASES:
        raise UnknownTeamError(
            f"unknown team {name!r}; known teams: {', '.join(sorted(_REGISTRY))} (a team of "
            "your own: --team-module FILE.py:Class, or a package's 'antsoccer.teams' entry "
            "point)"
        )
    return _REGISTRY[_ALIASES[key]]


def ladder_team_names() -> list[str]:
    """The fifteen TeamBots ladder teams (spec/ladder) that are registered, by name."""
    return sorted(s.name for s in _REGISTRY.values()
                  if dispatch.BRISPEC <= s.team_id <= dispatch.SIBHETEROG)


def team_names() -> list[str]:
    return sorted(_REGISTRY)


def all_teams() -> list[TeamSpec]:
    """Every team: built-in, registered, and those of installed packages (entry points)."""
    load_entry_point_teams()
    return [_REGISTRY[n] for n in team_names()]


# -- users' teams: checked, then registered by name ------------------------------------

ENTRY_POINT_GROUP = "antsoccer.teams"
_entry_points_loaded = False


def check_team_class(cls, where: str) -> type:
    """`cls` itself if it is a :class:`~antsoccer.teams.base.Team` subclass, else a
    ConfigError naming `where`."""
    from antsoccer.teams.base import Team

    if not (inspect.isclass(cls) and issubclass(cls, Team)):
        raise ConfigError(f"{where} is not a subclass of antsoccer.Team")
    return cls


def register_user_team(cls: type, name: str, where: str) -> TeamSpec:
    """Register a user's Team subclass under `name` (one word, no commas), refusing a
    built-in team's name or one another class already holds (ConfigError naming `where`)."""
    key = name.strip().lower()
    if not key or "," in key or any(c.isspace() for c in key):
        raise ConfigError(f"{where}: team name {name!r} must be one word without commas")
    existing = _REGISTRY.get(_ALIASES.get(key, ""))
    if existing is not None and existing.python_class is not cls:
        if existing.python_class is None:
            raise ConfigError(f"{where}: team name {key!r} is a built-in team's; give the "
                              "class another `name`")
        if existing.python_class.__qualname__ != cls.__qualname__:
            raise ConfigError(f"{where}: team name {key!r} is already taken by "
                              f"{existing.python_class.__qualname__}")
    return register_python_team(cls, name=key)


def _entry_points():
    from importlib.metadata import entry_points

    return list(entry_points(group=ENTRY_POINT_GROUP))


def load_entry_point_teams(only: str | None = None) -> None:
    """Register the teams of installed packages (group ``antsoccer.teams``): the one named
    `only`, or all of them.  A broken entry point named `only` is an error; others are
    skipped (they belong to packages the user is not asking about)."""
    global _entry_points_loaded
    if only is None and _entry_points_loaded:
        return
    for ep in _entry_points():
        if only is not None and ep.name.strip().lower() != only.strip().lower():
            continue
        where = f"team {ep.name!r} (entry point {ep.value} of group {ENTRY_POINT_GROUP})"
        try:
            cls = ep.load()
            register_user_team(check_team_class(cls, where), ep.name, where)
        except ConfigError:
            if only is not None:
                raise
        except Exception as exc:
            if only is not None:
                raise UnknownTeamError(f"{where} cannot be loaded: {type(exc).__name__}: "
                                       f"{exc}".replace("\n", " ")) from None
    if only is None:
        _entry_points_loaded = True


# -- the built-in teams ----------------------------------------------------------------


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
