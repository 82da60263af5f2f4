"""The slow, readable reference world: the oracle for the compiled tick.

Written object by object after ``shared/spec/soccerbots.md`` ("Exact semantics"), in the
style of the original Java: vectors that store both (x, y) and (r, t), robots that turn
then move, a ball that bounces, reflects, decelerates and scores.  Nothing here is fast;
everything here is meant to be read.  :mod:`antsoccer.sim.physics` must agree with it
bit for bit.
"""

from __future__ import annotations

import math

from antsoccer.config import MatchConfig
from antsoccer.sim import fdlibm
from antsoccer.sim.formation import spots
from antsoccer.sim.jrandom import JavaRandom

TWO_PI = 2 * math.pi
PI = math.pi


def atan2(y: float, x: float) -> float:
    return fdlibm.atan2(y, x)


def sin(a: float) -> float:
    return fdlibm.sin(a)


def cos(a: float) -> float:
    return fdlibm.cos(a)


def clip_rad(a: float) -> float:
    """Normalise an angle to [0, 2pi) (TeamBots' ClipRad)."""
    while a >= TWO_PI:
        a -= TWO_PI
    while a < 0:
        a += TWO_PI
    return a


def normalize_rad(a: float) -> float:
    """Normalise an angle to [0, 2pi] ("while above 2pi subtract, while below 0 add")."""
    while a > TWO_PI:
        a -= TWO_PI
    while a < 0:
        a += TWO_PI
    return a


def best_turn(a: float, b: float) -> float:
    """Signed shortest turn from heading a to heading b, in [-pi, pi] (BestTurnRad)."""
    rot = clip_rad(b) - clip_rad(a)
    if rot > PI:
        rot -= TWO_PI
    elif rot < -PI:
        rot += TWO_PI
    return rot


class Vec2:
    """A 2-D vector that keeps its polar form (r, t) beside (x, y), like TeamBots' Vec2."""

    __slots__ = ("x", "y", "r", "t")

    def __init__(self, x: float, y: float):
        self.x, self.y = x, y
        self.r = math.sqrt(x * x + y * y)
        self.t = atan2(y, x)

    def copy(self) -> Vec2:
        v = Vec2.__new__(Vec2)
        v.x, v.y, v.r, v.t = self.x, self.y, self.r, self.t
        return v

    def _rederive(self) -> None:
        self.r = math.sqrt(self.x * self.x + self.y * self.y)
        if self.r > 0:
            self.t = atan2(self.y, self.x)

    def add(self, other: Vec2) -> None:
        self.x += other.x
        self.y += other.y
        self._rederive()

    def sub(self, other: Vec2) -> None:
        self.x -= other.x
        self.y -= other.y
        self._rederive()

    def setx(self, x: float) -> None:
        self.x = x
        self._rederive()

    def sety(self, y: float) -> None:
        self.y = y
        self._rederive()

    def setr(self, m: float) -> None:
        # the components use m as given; a negative length then flips the stored angle
        self.x = m * cos(self.t)
        self.y = m * sin(self.t)
        if m < 0:
            self.t = clip_rad(self.t + PI)
            m = -m
        self.r = m

    def sett(self, a: float) -> None:
        a = normalize_rad(a)
        self.t = a
        self.x = self.r * cos(a)
        self.y = self.r * sin(a)


def polar(r: float, t: float) -> Vec2:
    """A vector of length r at angle t, built with ``sett`` (so t is normalised first)."""
    v = Vec2(0.0, 0.0)
    v.r = r
    v.sett(t)
    return v


def distance(ax: float, ay: float, bx: float, by: float) -> float:
    dx, dy = ax - bx, ay - by
    return math.sqrt(dx * dx + dy * dy)


class Robot:
    """A SocSmall robot: position, heading vector, and this tick's commands."""

    def __init__(self, team: int, index: int, player: int):
        self.team = team  # 0 West, 1 East
        self.index = index  # global scene index
        self.player = player
        self.pos = Vec2(0.0, 0.0)
        self.steer = Vec2(1.0, 0.0)
        self.desired_heading = 0.0
        self.desired_speed = 0.0

    def place(self, x: float, y: float, goal_x: float) -> None:
        """Put the robot on a spot, facing the opponent goal centre (raw atan2 heading)."""
        self.pos = Vec2(x, y)
        self.steer = Vec2(goal_x - x, 0.0 - y)

    @property
    def heading(self) -> float:
        return self.steer.t


class Ball:
    def __init__(self):
        self.pos = Vec2(0.0, 0.0)
        self.vel = Vec2(0.0, 0.0)
        self.vel.t = 5.5  # zero length; the stored angle only fixes the zeros' signs
        self.vel.setr(0.0)
        self.shot_clock = 60.0
        self.stag_avg = 0.0


class ReferenceWorld:
    """One game of the SoccerBots world, stepped one tick at a time with given commands."""

    def __init__(self, cfg: MatchConfig, seed: int):
        self.cfg = cfg
        f, r = cfg.field, cfg.robot
        self.L, self.W, self.G = f.half_length, f.half_width, f.goal_half_width
        self.R = r.radius
        self.ball_r = cfg.ball.radius
        self.dt = cfg.rules.dt
        self.max_turn = r.max_turn_rate * self.dt
        self.corners = [(sx * f.corner_x, sy * f.corner_y) for sx in (1, -1) for sy in (1, -1)]
        self.corner_r = f.corner_radius
        self.symmetric = cfg.profile == "symmetric"
        self.rng = JavaRandom(seed + 5)
        self.robots: list[Robot] = []
        n_w, n_e = cfg.west_size, cfg.east_size
        for team, n in ((0, n_w), (1, n_e)):
            for j in range(n):
                self.robots.append(Robot(team, len(self.robots), (j + 1) % n))
        self.ball = Ball()
        self.score = [0, 0]
        self.time_ms = 0
        self.tick = 0
        self.just_scored = [0, 0]
        self.kickoff_team = 0  # West kicks off first
        self.goal_this_tick = False
        self.place_formation()
        self.zero_length_step()

    # -- formation ---------------------------------------------------------------------
    def goal_x(self, team: int) -> float:
        """x of the goal that `team` attacks."""
        return self.L if team == 0 else -self.L

    def place_robot(self, rob: Robot) -> None:
        n = self.cfg.west_size if rob.team == 0 else self.cfg.east_size
        j = rob.index if rob.team == 0 else rob.index - self.cfg.west_size
        pts = spots(n, rob.team == 1, rob.team == self.kickoff_team, self.L, self.W)
        rob.place(float(pts[j, 0]), float(pts[j, 1]), self.goal_x(rob.team))

    def place_formation(self) -> None:
        for rob in self.robots:
            self.place_robot(rob)

    def zero_length_step(self) -> None:
        """The loader's step of length 0 before tick 0: headings normalised, ball re-centred."""
        for rob in self.robots:
            rob.steer.sett(normalize_rad(rob.steer.t))
        self.reset_ball()  # the stagnation average starts at 0, so the rule fires once

    # -- sensing -------------------------------------------------------------------------
    def can_kick(self, rob: Robot) -> bool:
        spot = Vec2(rob.steer.x, rob.steer.y)
        spot.setr(self.cfg.robot.kick_spot)
        spot.add(rob.pos)
        d = distance(self.ball.pos.x, self.ball.pos.y, spot.x, spot.y)
        return d <= self.cfg.robot.kick_range

    # -- ball velocity changes -------------------------------------------------------------
    def draw_noise(self) -> float:
        u = self.rng.next_double()
        if self.symmetric:
            u -= 0.5
        return self.cfg.ball.noise * u

    def set_ball_velocity(self, speed: float, angle: float) -> None:
        """A push or kick replaces the ball velocity and turns it by one noise draw.

        The velocity handed over is built from (speed, angle) with `sett` (angle normalised);
        the ball rebuilds it from its components (length by sqrt, angle by atan2)."""
        given = polar(speed, angle)
        v = Vec2(given.x, given.y)
        v.sett(v.t + self.draw_noise())
        self.ball.vel = v

    def kick(self, rob: Robot) -> bool:
        if not self.can_kick(rob):
            return False
        # along the stored heading angle, not one re-derived by atan2
        self.set_ball_velocity(self.cfg.robot.kick_speed, rob.steer.t)
        return True

    def reset_ball(self) -> None:
        self.ball.pos.setr(0.0)  # the zeros keep the signs of the position's direction
        self.ball.vel.setr(0.0)
        self.ball.shot_clock = self.cfg.rules.shot_clock_s

    # -- one tick ------------------------------------------------------------------------
    def step(self, headings, speeds, kicks) -> list[bool]:
        """Advance one tick with these commands (per robot, scene order). Returns who kicked."""
        # (1) control phase: commands are set, kicks act at once in scene order
        kicked = []
        for rob, h, s, k in zip(self.robots, headings, speeds, kicks):
            rob.desired_heading = clip_rad(h)
            rob.desired_speed = min(max(s, 0.0), 1.0)
            kicked.append(bool(k) and self.kick(rob))
        self.just_scored = [0, 0]
        # (2) the ball
        self.goal_this_tick = False
        self.ball_step()
        # (3) the robots, one at a time, West first, each team in scene order
        for rob in self.robots:
            self.robot_step(rob)
            if self.goal_this_tick:
                self.place_robot(rob)
        self.tick += 1
        self.time_ms = int(round(self.tick * self.dt * 1000))
        return kicked

    def ball_step(self) -> None:
        b, dt = self.ball, self.dt
        start_x, start_y = b.pos.x, b.pos.y
        b.shot_clock -= dt
        step = Vec2(b.vel.x, b.vel.y)  # rebuilt from the velocity's components
        step.setr(step.r * dt)
        tent = b.pos.copy()
        tent.add(step)
        # wall bounces: the step is flipped, not mirrored about the wall
        br = self.ball_r
        if tent.x + br >= self.L and abs(tent.y) > self.G:
            b.vel.setx(-abs(b.vel.x))
            step.setx(-abs(step.x))
        elif (
            (tent.x - br <= -self.L) if self.symmetric else (tent.x + br <= -self.L)
        ) and abs(tent.y) > self.G:
            b.vel.setx(abs(b.vel.x))
            step.setx(abs(step.x))
        tent = b.pos.copy()
        tent.add(step)
        if tent.y + br >= self.W:
            b.vel.sety(-abs(b.vel.y))
            step.sety(-abs(step.y))
        elif tent.y - br <= -self.W:
            b.vel.sety(abs(b.vel.y))
            step.sety(abs(step.y))
        tent = b.pos.copy()
        tent.add(step)
        # contact with the first obstacle in order (corners, then robots): reflect, stay
        obstacle = None
        for cx, cy in self.corners:
            if distance(tent.x, tent.y, cx, cy) <= self.corner_r:
                obstacle = (cx, cy)
                break
        if obstacle is None:
            for rob in self.robots:
                if distance(tent.x, tent.y, rob.pos.x, rob.pos.y) <= self.R:
                    obstacle = (rob.pos.x, rob.pos.y)
                    break
        if obstacle is not None:
            n = atan2(obstacle[1] - tent.y, obstacle[0] - tent.x)
            b.vel.sett(PI + best_turn(b.vel.t, n) + n)
        else:
            b.pos = tent
        # deceleration along the stored angle
        b.vel.setr(max(0.0, b.vel.r - self.cfg.ball.deceleration * dt))
        # goal
        if (b.pos.x > self.L or b.pos.x < -self.L) and abs(b.pos.y) < self.G:
            scorer = 0 if b.pos.x > self.L else 1
            self.score[scorer] += 1
            self.just_scored = [1, -1] if scorer == 0 else [-1, 1]
            self.kickoff_team = 1 - scorer
            self.goal_this_tick = True
            self.reset_ball()
        if b.shot_clock <= 0:
            self.reset_ball()
        d = distance(b.pos.x, b.pos.y, start_x, start_y)
        b.stag_avg = self.cfg.rules.stagnation_decay * b.stag_avg + d
        if b.stag_avg < self.cfg.rules.stagnation_threshold:
            self.reset_ball()

    def robot_step(self, rob: Robot) -> None:
        R, dt = self.R, self.dt
        turn = best_turn(rob.steer.t, rob.desired_heading)
        turn = max(-self.max_turn, min(self.max_turn, turn))
        rob.steer.sett(normalize_rad(rob.steer.t + turn))
        vel = Vec2(rob.steer.x, rob.steer.y)
        vel.setr(self.cfg.robot.max_speed * rob.desired_speed)
        step = Vec2(vel.x, vel.y)  # the step is rebuilt from the velocity's components
        step.setr(step.r * dt)
        tent = rob.pos.copy()
        tent.add(step)
        if tent.x + R > self.L or tent.x - R < -self.L:
            vel.setx(0.0)
            step.setx(0.0)
        if tent.y + R > self.W or tent.y - R < -self.W:
            vel.sety(0.0)
            step.sety(0.0)
        tent = rob.pos.copy()
        tent.add(step)
        blocked = any(
            distance(tent.x, tent.y, cx, cy) - self.corner_r < R for cx, cy in self.corners
        ) or any(
            other is not rob and distance(tent.x, tent.y, other.pos.x, other.pos.y) - R < R
            for other in self.robots
        )
        # the push uses the tentative position, blocked or not
        ball = self.ball
        d = distance(ball.pos.x, ball.pos.y, tent.x, tent.y)
        if d < R:
            out = Vec2(ball.pos.x - tent.x, ball.pos.y - tent.y)
            out.setr(R - d)
            ball.pos.add(out)
            self.set_ball_velocity(vel.r, out.t)
        if not blocked:
            rob.pos = tent
