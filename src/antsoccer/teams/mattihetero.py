"""MattiHetero (Matthias Felber's team, built from BasicTeam), decision-exact
(``spec/ladder/MattiHetero.md``).

Egocentric vectors in global axes, m and rad.  A robot that thinks it is *closest* to
the ball (no teammate surface nearer than 0.9 x my distance, to the ball or to a point
0.12 m behind it: often several robots) goes round the ball to a spot 0.018 m from it on
the far side from their goal (swinging round by 1.2 asin(R/|ball|) when the spot is
across the ball) and steers straight at the ball when a shot along the ball bearing
"looks good".  The others take roles by player number: player 0 keeps goal, 2 / 4 run
the left / right wings beside the ball, the rest go round the ball too, side-stepping a
teammate within 0.24 m.  Anyone kicks when it can and the shot value along its *current*
heading is positive.  Speed 1, or 0.5 when near its target but facing away.

Quirks kept (page M.11): the kick is tested on the current heading; the goal-mouth
bonus looks at the ball bearing whatever the shot direction; an opponent near the line
*behind* me vetoes a shot; the wing tests subtract the global robot y from the ego ball
y; the 0.9 "closest" factor and its second point behind the ball; the back spot is a
target only when a teammate is within 0.24 m; their goal moved 0.06 m into the field.
Java's ``Math.asin`` is fdlibm's (:func:`antsoccer.sim.fdlibm.asin`).  No memory.
"""

from numba import njit

from antsoccer.sim.fdlibm import asin, sin
from antsoccer.sim.sensing import (
    can_kick,
    ego_ball,
    ego_our_goal,
    ego_their_goal,
    heading,
    player_number,
    position,
    sense_robots,
    side_of,
    team_range,
)
from antsoccer.sim.state import C_HEADING, C_KICK, C_SPEED
from antsoccer.sim.vec import PI, setr, sett, setx, sety, vadd, vec, vlen, vsub, wrap_pi

R = 0.06  # ROBOT_RADIUS (= abstract_robot.RADIUS)
DEFENSE_RADIUS = 0.6
PASS_DISTANCE = 0.4
GOAL_WIDTH = 0.45
CLOSEST_FACTOR = 0.9
AROUND_BALL = R * 0.3  # 0.018
AROUND_PLAYER = 1.9 * R  # 0.11399999999999999
DRIBBLE_CHEAT = 0.5
WING_Y = 0.55
DODGE = 4 * R  # 0.24
GOALIE_Y = 0.25
SLOW = 0.5
HALF_PI = PI / 2
SIXTH_PI = PI / 6
SENTINEL = 99999.0
FAR = 9999.0


@njit(cache=True)
def side_sign(ph, k):
    """SIDE: -1 West, +1 East (the sign of ourGoal.x at Configure)."""
    return -1.0 if side_of(ph, k) == 0 else 1.0


@njit(cache=True)
def toward(a, b):
    """``toward(a, b)``: ``new Vec2(b.x, b.y)`` minus a (vector a -> b)."""
    return vsub(vec(b[0], b[1]), a)


@njit(cache=True)
def rotate(v, a):
    """``v.sett(v.t + a)``."""
    return sett(v, v[3] + a)


@njit(cache=True)
def behind_ball(ball, og, tg):
    """``behindball()``: 0.06 m away from their goal (attack) or 0.09 m toward ours."""
    b = toward(ball, og)
    if b[2] > DEFENSE_RADIUS:
        return setr(toward(tg, ball), R * 1.0)
    return setr(b, R * 1.5)


@njit(cache=True)
def mate_dist(sx, sy, mates, n_m):
    """Least |copy(t) - spot| over the teammates (9999 when there are none)."""
    best = FAR
    for i in range(n_m):
        d = vlen(mates[i, 0] - sx, mates[i, 1] - sy)
        if d < best:
            best = d
    return best


@njit(cache=True)
def closest_to(spot, bb, ball, mates, n_m):
    """``iAmClosestTo(spot)``: no teammate clearly (x 0.9) nearer spot or the point 0.12 m
    behind the ball (bb = behindball())."""
    if mate_dist(spot[0], spot[1], mates, n_m) > CLOSEST_FACTOR * spot[2]:
        return True
    behind = vadd(setr(bb, 2 * R), ball)
    return mate_dist(behind[0], behind[1], mates, n_m) > CLOSEST_FACTOR * behind[2]


@njit(cache=True, error_model="numpy")  # 0.06 / |ball| is +inf when |ball| = 0 (Java)
def around_ball(s, ball, have_ball):
    """``findAroundBall(s)`` for s a behindball offset; have_ball: () -> iHaveBall."""
    bs = vadd(setr(s, AROUND_BALL), ball)
    me_t = toward(ball, (0.0, 0.0, 0.0, 0.0))[3]
    if abs(wrap_pi(s[3] - me_t)) > HALF_PI:  # the spot is across the ball: swing round
        a = 1.2 * asin(min(1.0, R / ball[2]))
        return rotate(bs, a if wrap_pi(bs[3] - ball[3]) > 0.0 else -a)
    if bs[2] < R and have_ball:
        return rotate(bs, DRIBBLE_CHEAT if wrap_pi(bs[3] - ball[3]) > 0.0 else -DRIBBLE_CHEAT)
    return bs


@njit(cache=True, error_model="numpy")  # |p| = 0: 1.9R / 0 = +inf, min = 1 (Java)
def around_player(p, spot):
    """``findAroundPlayer(p, spot)``: spot, swung round the teammate p when across it."""
    tps = toward(p, spot)
    bs = vadd(tps, p)
    if abs(wrap_pi(tps[3] - toward(p, (0.0, 0.0, 0.0, 0.0))[3])) > HALF_PI:
        a = 1.2 * asin(min(1.0, AROUND_PLAYER / p[2]))
        return rotate(bs, a if wrap_pi(bs[3] - p[3]) > 0.0 else -a)
    return bs


@njit(cache=True, error_model="numpy")  # 0.06 / |t| is +-inf for a zero-length t (Java)
def shot_value(theta, ball, tg, lpost_t, rpost_t, mates, n_m, opps, n_o):
    """``shotValue(theta)``: pass bonuses, the goal-mouth bonus (tested on the ball
    bearing), and -1 when an opponent is within R of the line through me."""
    value = 0.0
    for i in range(n_m):
        tr = mates[i, 2]
        if tr < PASS_DISTANCE:
            tt = mates[i, 3]
            d = wrap_pi(tt - theta)
            if wrap_pi(tg[3] - tt) < 0.0:
                if d > R / tr:
                    v = 1.0 - d / SIXTH_PI
                    if v > 0.0:
                        value += v
            elif d < (-R) / tr:
                v = 1.0 + d / SIXTH_PI
                if v > 0.0:
                    value += v
    g = wrap_pi(ball[3] - tg[3])
    if g < wrap_pi(lpost_t - tg[3]) and g > wrap_pi(rpost_t - tg[3]):
        value += 3.5 if tg[2] < PASS_DISTANCE else 0.7
    for i in range(n_o):
        if abs(sin(wrap_pi(opps[i, 3] - theta))) * opps[i, 2] < R:
            value = -1.0
    return value


@njit(cache=True)
def decide_one(st, ph, k, mates, opps):
    """(heading, speed, kick wanted) of robot k."""
    side = side_sign(ph, k)
    ball = ego_ball(st, k)
    px, py = position(st, k)
    og = ego_our_goal(st, ph, k)
    tg = ego_their_goal(st, ph, k)
    tg = setx(tg, tg[0] + side * R)
    post = (side * GOAL_WIDTH) / 2.5
    lpost_t = vec(tg[0], tg[1] - post)[3]
    rpost_t = vec(tg[0], tg[1] + post)[3]
    n_m, n_o = sense_robots(st, ph, k, mates, opps)
    cm = (SENTINEL, 0.0, SENTINEL, 0.0)
    for i in range(n_m):
        if mates[i, 2] < cm[2]:
            cm = (mates[i, 0], mates[i, 1], mates[i, 2], mates[i, 3])
    num = player_number(ph, k)
    steer = heading(st, k)

    bb = behind_ball(ball, og, tg)
    wr = min(vlen(ball[0] - tg[0], ball[1] - tg[1]) / 4 + 0.15, 0.3)
    closest = closest_to(ball, bb, ball, mates, n_m)
    have_ball = closest and abs(wrap_pi(tg[3] - ball[3])) < HALF_PI
    result = around_ball(bb, ball, have_ball)
    if closest:
        if shot_value(ball[3], ball, tg, lpost_t, rpost_t, mates, n_m, opps, n_o) > 0.0:
            result = ball
    elif num == 0:  # goalie
        tmp = vsub(ball, og)  # our goal -> ball
        if tmp[0] * side < -2 * DEFENSE_RADIUS:
            tmp = sety(vadd(setr(tmp, DEFENSE_RADIUS), og), ball[1])
        elif tmp[2] > DEFENSE_RADIUS:
            tmp = vadd(setr(tmp, min(tmp[2] - DEFENSE_RADIUS, DEFENSE_RADIUS)), og)
        else:
            if tmp[1] > GOALIE_Y:
                tmp = sety(tmp, GOALIE_Y)
            if tmp[1] < -GOALIE_Y:
                tmp = sety(tmp, -GOALIE_Y)
            tmp = vadd(setx(tmp, 0.0), og)
        result = tmp
    elif num == 2 and (-side) * (ball[1] - py) < WING_Y:  # left wing
        lw = setr(rotate(bb, -HALF_PI), wr)
        result = vadd(vadd(bb, lw), ball)
    elif num == 4 and side * (ball[1] - py) < WING_Y:  # right wing
        rw = setr(rotate(bb, HALF_PI), wr)
        result = vadd(vadd(bb, rw), ball)
    elif cm[2] < DODGE:
        if ball[0] * side < 0.0:
            bw = vec(side * 0.4, 0.0)
        else:
            bw = setr(bb, 0.25)
        result = around_player(cm, vadd(vadd(bb, ball), bw))

    slow = (result[2] < 2 * R and abs(wrap_pi(steer - result[3])) > HALF_PI) or (
        result[2] < 0.02 and ball[2] > 2 * R)
    kick = can_kick(st, ph, k) and (
        shot_value(steer, ball, tg, lpost_t, rpost_t, mates, n_m, opps, n_o) > 0.0)
    return result[3], SLOW if slow else 1.0, kick


@njit(cache=True)
def decide(st, ph, side, fmem, imem, aux, mates, opps):
    first, stop = team_range(ph, side)
    for k in range(first, stop):
        h, s, kick = decide_one(st, ph, k, mates, opps)
        st.commands[k, C_HEADING] = h
        st.commands[k, C_SPEED] = s
        st.commands[k, C_KICK] = 1.0 if kick else 0.0
