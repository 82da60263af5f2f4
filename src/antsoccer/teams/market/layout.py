"""MarketTeam's roles, sizes and memory layout: where each number lives in ``fmem``
(float64) and ``imem`` (int64), the two arrays of one side's memory for one game.

``fmem``: the parameter vector (:mod:`~antsoccer.teams.market.params`), then one block of
observations per robot (local index kl), then scratch views; ``imem``: counters, the
auction's memo, then one block of beliefs and allocations per robot.
"""

from __future__ import annotations

from antsoccer.teams.market import params as MP

GOALIE, ATTACKER, DEFENDER, SECONDARY = 0, 1, 2, 3
ROLE_NAMES = ("goalie", "attacker", "defender", "support")
#: what MarketTeam writes in recordings' aux[k, 0]
TEAM_INFO = {"kind": "market", "roles": list(ROLE_NAMES)}

NMAX = 11  # robots per team
GRID = 1073741824.0  # 2^30: views are rounded to multiples of 2^-30 m
IGRID = 1.0 / GRID  # exact (a power of two)
MOVE_MIN = 0.003  # m per tick: a displacement this long gives a direction of motion
JUMP = 0.05  # m per tick: longer displacements are resets (formation, centre spot)
BALL_JUMP = 0.1
JAM_DECAY = 0.9  # per tick: the running mean of the ball's position
BALL_RADIUS_SHOT = 0.02

# -- fmem layout --
F_PRM = 0
F_OBS = MP.N_PARAMS  # one block per robot (local index kl)
O_BPX, O_BPY, O_BVX, O_BVY = 0, 1, 2, 3  # previous ball, estimated ball velocity (m/s)
O_BMX, O_BMY = 4, 5  # running mean of the ball's position (a jammed ball stays near it)
O_PREV = 6  # previous positions of the teammates, [NMAX, 2]
O_HEAD = O_PREV + 2 * NMAX  # directions of motion of the teammates, [NMAX, 2]
O_STILL = O_HEAD + 2 * NMAX  # ticks since each teammate last moved, [NMAX]
OBS = O_STILL + NMAX
F_TX = F_OBS + NMAX * OBS  # scratch: the team's positions (own frame, rounded), [NMAX, 2]
F_OX = F_TX + 2 * NMAX  # scratch: the opponents' positions, [NMAX, 2]
F_IV = F_OX + 2 * NMAX  # scratch: blocked intervals of the goal mouth, [NMAX, 2]
F_MEMO = F_IV + 2 * NMAX  # the view of this tick's last auction: ball, team, opponents
F_SIZE = F_MEMO + 2 + 4 * NMAX

# -- imem layout --
I_N = 0  # team size
I_KICKS, I_SHOTS, I_CLEARS = 1, 2, 3  # counters of this game
I_HAVE = 4  # per robot: 1 once it has a previous observation, [NMAX]
I_MEMO = 15  # the robot whose auction of this tick is in F_MEMO (-1: none)
I_MEMO_ATT, I_MEMO_DEF, I_MEMO_NOPP = 16, 17, 18  # its beliefs before it, its n_opps
I_MEMO_NO = 19  # 1: never reuse an auction (tests)
I_RECOMPUTED = 20  # auctions computed this game (the others reused an identical one)
I_OBS = 21  # one block per robot
B_ATT, B_DEF = 0, 1  # belief: current attacker / defender (local index, -1 none)
B_ROLE = 2  # the allocation this robot computed: role of each local index, [NMAX]
B_POINT = B_ROLE + NMAX  # support point (0: +n side, 1: -n side) of each, [NMAX]
OBSI = B_POINT + NMAX
I_SIZE = I_OBS + NMAX * OBSI
