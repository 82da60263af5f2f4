"""MarketTeam: market-driven role allocation on GA-tuned potential fields (``opponents.md`` 9).

The paper's strong opponent, never published; our design after Köse, Meriçli, Kaplan &
Akın (ISCIS / FIRA 2003) and Kaplan & Akın (TAINN 2003).  Every number is a named,
bounded slot of one parameter vector (:mod:`~antsoccer.teams.market.params`).

**Roles** (``aux[k, 0]``): 0 goalie (player 0, fixed), 1 primary attacker, 2 defender,
3 secondary attacker; the support point (0: +n, 1: -n) in ``aux[k, 1]``.  Every tick every
field robot runs the auction from its own view; everyone sees everything, so all reach the
same allocation without messages.

The rooms:

- :mod:`~antsoccer.teams.market.params`: the parameter vector (names, bounds, defaults,
  the versioned JSON file; the package's defaults are a GA result);
- :mod:`~antsoccer.teams.market.layout`: roles and where each number lives in the memory;
- :mod:`~antsoccer.teams.market.view`: what each robot sees and estimates (rounded views);
- :mod:`~antsoccer.teams.market.roles`: the auction of attacker, defender and supporters;
- :mod:`~antsoccer.teams.market.behaviours`: one force field per role, built from
  :mod:`antsoccer.behaviors.fields`, and the kicks;
- :mod:`~antsoccer.teams.market.aim`: the aim point, the dodge, jams, shots;
- :mod:`~antsoccer.teams.market.geometry`: small geometry and a portable atan2;
- :mod:`~antsoccer.teams.market.kernel`: one tick of the team (``decide``) and its memory.

Memory: ``fmem`` = the parameter vector, then per-robot observation blocks and scratch;
``imem`` = per-robot beliefs and allocations (the ``F_*``/``I_*`` constants of
:mod:`~antsoccer.teams.market.layout`).  Trigonometry is fdlibm's sincos and a polynomial
atan2 (plain IEEE arithmetic), so games are the same on every machine.
"""

from antsoccer.teams.market.aim import aim_point, shot_ok
from antsoccer.teams.market.kernel import (
    PARAMS_ENV,
    allocation,
    decide,
    make_memory,
    memory,
    reset_game,
)
from antsoccer.teams.market.layout import (
    ATTACKER,
    B_ATT,
    B_DEF,
    B_POINT,
    B_ROLE,
    DEFENDER,
    F_OBS,
    F_OX,
    F_SIZE,
    F_TX,
    GOALIE,
    I_MEMO_NO,
    I_OBS,
    I_RECOMPUTED,
    I_SIZE,
    NMAX,
    O_HEAD,
    O_STILL,
    OBSI,
    ROLE_NAMES,
    SECONDARY,
    TEAM_INFO,
)
from antsoccer.teams.market.roles import auction, defence_point, fixed_roles, support_point

__all__ = [
    "ATTACKER", "B_ATT", "B_DEF", "B_POINT", "B_ROLE", "DEFENDER", "F_OBS", "F_OX", "F_SIZE",
    "F_TX", "GOALIE", "I_MEMO_NO", "I_OBS", "I_RECOMPUTED", "I_SIZE", "NMAX", "O_HEAD",
    "O_STILL", "OBSI", "PARAMS_ENV", "ROLE_NAMES", "SECONDARY", "TEAM_INFO", "aim_point",
    "allocation", "auction", "decide", "defence_point", "fixed_roles", "make_memory",
    "memory", "reset_game", "shot_ok", "support_point",
]
