"""Java static fields shared by both sides when a team plays itself: part of the match set-up.

A Java class's static fields exist once per JVM.  In TeamBots every robot's
``configure()`` runs before the first tick, in listing order (West 1st..5th, then East
1st..5th), so when both teams are of one class the East team's 5th robot writes last and
both teams read its values (``shared/spec/ladder/README.md``, "Static fields").  A team
view cannot tell a team that its opponent is itself, so the match set-up says so:

- a team keeps such a static in a slot of its memory (``make_memory(cfg, side, seed)``
  writes the value that team's own ``configure()`` calls leave there) and declares the slot
  with :class:`Statics` in its :class:`~antsoccer.teams.registry.TeamSpec`;
- whatever builds the memories of a game (:func:`game_memories`, or :func:`side_memory` for
  one side) gives every declared slot of both sides the value of the side configured last
  (East) when both sides' ``Statics.owner`` is the same Java class.

Every path that builds team memory goes through these two functions: ``match.Game`` (so
``play_game``, the recorder, the tournament and every other driver of games),
``verify`` (replays of original games), ``breakdown``, ``sim.world.World.decide`` and the
environments' opponent.  A team's kernel just reads its slot.

Only "the last ``configure()`` wins" statics are modelled (the only kind among the
TeamBots teams: DTeam's ``SIDE``, JunTeamHeteroG's ``sideFlag``); statics written during
play would need one shared block that both kernels write, which no team needs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: the side whose configure() calls run last (East: listed after West), whose statics win
LAST_CONFIGURED = 1


@dataclass(frozen=True)
class Statics:
    """The static fields a team keeps in its memory.

    owner: the Java class that declares them (teams of one owner share them, as a class
    and its subclasses do in the JVM); ints / floats: indices into the team's int64 /
    float64 memory that hold them.
    """

    owner: str
    ints: tuple[int, ...] = ()
    floats: tuple[int, ...] = ()


def blank_memory():
    """The memory of a team that has none (or of a side not played by a built-in team)."""
    return np.zeros(1), np.zeros(1, np.int64)


def shares_statics(a, b) -> bool:
    """True when teams a and b (TeamSpecs, or None for a Python team or the environments'
    agents) share static fields: both declare Statics of the same owner class."""
    sa = getattr(a, "statics", None)
    sb = getattr(b, "statics", None)
    return sa is not None and sb is not None and sa.owner.lower() == sb.owner.lower()


def _with_statics_of(mem, src, statics: Statics):
    """Copy of memory ``mem`` (fmem, imem) with the static slots set from ``src``'s (the
    caller's arrays are never written)."""
    f, i = mem
    if statics.floats:
        f = np.array(f, dtype=np.float64, copy=True)
        f[list(statics.floats)] = np.asarray(src[0])[list(statics.floats)]
    if statics.ints:
        i = np.array(i, dtype=np.int64, copy=True)
        i[list(statics.ints)] = np.asarray(src[1])[list(statics.ints)]
    return f, i


def game_memories(cfg, specs, seed: int, given=(None, None)):
    """[(fmem, imem) of West, (fmem, imem) of East] for one game.

    specs: the two sides' TeamSpecs (None for a side played by Python code: it gets
    :func:`no_memory`); given: memories supplied by the caller (e.g. a trained learner's),
    used instead of ``make_memory`` where not None.  When both sides share statics
    (:func:`shares_statics`), the declared slots of every side get East's values.
    """
    mems = []
    for side, spec in enumerate(specs):
        if given is not None and given[side] is not None:
            mems.append(given[side])
        elif spec is None:
            mems.append(blank_memory())
        else:
            mems.append(spec.make_memory(cfg, side, int(seed)))
    if shares_statics(*specs):
        last = mems[LAST_CONFIGURED]
        for side, spec in enumerate(specs):
            if side != LAST_CONFIGURED:
                mems[side] = _with_statics_of(mems[side], last, spec.statics)
    return mems


def side_memory(spec, cfg, side: int, seed: int, opponent=None):
    """(fmem, imem) of team ``spec`` on ``side`` for a game against ``opponent`` (a
    TeamSpec, or None for a team that is not a built-in one): :func:`game_memories`' value
    for that side, the opponent's memory made only when the statics are shared."""
    if not shares_statics(spec, opponent):
        return spec.make_memory(cfg, side, int(seed))
    specs = [spec, opponent] if side == 0 else [opponent, spec]
    return game_memories(cfg, specs, seed)[side]
