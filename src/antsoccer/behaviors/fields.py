"""Force fields: small compiled functions on Cartesian vectors, for every team that steers
by fields (the learning team's actions, MarketTeam's behaviours).

The two Braitenberg primitives of ``shared/spec/learning-team.md`` section 1, "move towards
a point" (aggression) and "move away from a point" (fear), plus the fields that are always
added (robots, walls) and the circular approach of the paper's Fig. 1.  Where two teams
weigh a field in a different order of operations (MarketTeam's games were tuned with its
own), the variant is a parameter or a sibling here, so that each keeps its games bit for
bit and the logic still lives once.

Conventions: every vector is a pair ``(x, y)`` in metres (or, for a force, dimensionless:
a force of length 1 means "full speed"), in any frame whose axes are the field's (the
learning team uses its own mirrored frame); an argument ``(dx, dy)`` is the vector *from
the robot to* the point concerned.  Shapes are the Arkin/Balch motor schemas:

- attraction: magnitude 1, fading linearly to 0 inside ``ramp`` of the point;
- repulsion: magnitude ``(S - d) / (S - s)`` for ``s < d < S``, 1 (saturated) for
  ``d <= s``, 0 beyond the sphere of influence S; d is the distance to the obstacle
  (robot centre to robot centre, robot centre to wall);
- the sum of the fields is turned into a command by :func:`to_command`: heading along the
  vector, speed = its length clipped to 1.

Nothing allocates; every function is ``@njit`` and callable from Python too.
"""

from __future__ import annotations

import math

from numba import njit

from antsoccer.sim.fdlibm import atan2, cos, sin
from antsoccer.sim.vec import CLEAR

#: a force no longer than this is zero: the robot stops (:func:`to_command`)
ZERO_FORCE = 1e-12


@njit(cache=True)
def unit(dx, dy):
    """(dx, dy) scaled to length 1; (1, 0) for the zero vector."""
    d = math.sqrt(dx * dx + dy * dy)
    if d <= 0.0:
        return 1.0, 0.0
    return dx / d, dy / d


@njit(cache=True)
def attraction(dx, dy, ramp):
    """Towards the point at (dx, dy): unit length, times d / ramp inside the ramp."""
    d = math.sqrt(dx * dx + dy * dy)
    if d <= 0.0:
        return 0.0, 0.0
    m = 1.0 if d >= ramp else d / ramp
    return m * dx / d, m * dy / d


@njit(cache=True)
def repulsion_magnitude(d, sphere, safety):
    """(S - d) / (S - s) inside the sphere, 1 inside the safety distance, 0 outside."""
    if d >= sphere:
        return 0.0
    if d <= safety:
        return 1.0
    return (sphere - d) / (sphere - safety)


@njit(cache=True)
def repulsion(dx, dy, sphere, safety):
    """Away from the point at (dx, dy) (a robot's centre, say)."""
    d2 = dx * dx + dy * dy
    if d2 > sphere * sphere * CLEAR:  # then sqrt(d2) >= sphere: skip the root
        return 0.0, 0.0
    d = math.sqrt(d2)
    if d <= 0.0 or d >= sphere:
        return 0.0, 0.0
    m = repulsion_magnitude(d, sphere, safety)
    return -m * dx / d, -m * dy / d


@njit(cache=True)
def weighted_repulsion(ax, ay, sphere, safety, gain):
    """`gain` times the repulsion from a point, in MarketTeam's arithmetic: (ax, ay) is the
    vector *from the point to the robot* (the way the push goes), and the push is
    ``gain * magnitude / d`` times it, for ``0 < d^2 < S^2`` (else none)."""
    d2 = ax * ax + ay * ay
    if not 0.0 < d2 < sphere * sphere:
        return 0.0, 0.0
    d = math.sqrt(d2)
    m = gain * repulsion_magnitude(d, sphere, safety) / d
    return m * ax, m * ay


@njit(cache=True)
def spring_away(dx, dy, sphere, safety):
    """"Away from" extended beyond the sphere as a pull back: magnitude (S - d) / (S - s)
    clipped to [-1, 1] (positive = away).  Used by support to keep a distance to the ball."""
    d = math.sqrt(dx * dx + dy * dy)
    if d <= 0.0:
        return 0.0, 0.0
    m = (sphere - d) / (sphere - safety)
    m = min(1.0, max(-1.0, m))
    return -m * dx / d, -m * dy / d


@njit(cache=True)
def robots_repulsion(vecs, n, sphere, safety):
    """Sum of :func:`repulsion` over the vectors vecs[i, 0:2] (i < n) to robot centres."""
    fx = 0.0
    fy = 0.0
    for i in range(n):
        rx, ry = repulsion(vecs[i, 0], vecs[i, 1], sphere, safety)
        fx += rx
        fy += ry
    return fx, fy


@njit(cache=True)
def walls_repulsion(x, y, half_length, half_width, goal_half_width, corner_x, corner_y,
                    corner_radius, sphere, safety):
    """Repulsion from the four walls and the four corner discs, for a robot at (x, y).

    The end walls do not push inside the goal mouth (``|y| < goal_half_width``): there is
    no wall there, and an attacker must be able to follow the ball into the goal.
    A corner is skipped beyond ``(corner_radius + sphere)^2 * CLEAR`` (squared distance to
    its centre), where it surely cannot push; see :func:`walls_field`.
    """
    reach = corner_radius + sphere
    return walls_field(x, y, half_length, half_width, goal_half_width, corner_x, corner_y,
                       corner_radius, sphere, safety, reach * reach * CLEAR)


@njit(cache=True)
def walls_field(x, y, half_length, half_width, goal_half_width, corner_x, corner_y,
                corner_radius, sphere, safety, corner_cut2):
    """:func:`walls_repulsion` with the corners' cut given: a corner disc whose centre is
    at a squared distance of `corner_cut2` or more is skipped (MarketTeam's cut is
    ``(corner_radius + sphere)^2`` exactly); nearer, it pushes when the gap to its rim is
    under the sphere."""
    fx = 0.0
    fy = 0.0
    if abs(y) >= goal_half_width:
        fx -= repulsion_magnitude(half_length - x, sphere, safety)
        fx += repulsion_magnitude(x + half_length, sphere, safety)
    fy -= repulsion_magnitude(half_width - y, sphere, safety)
    fy += repulsion_magnitude(y + half_width, sphere, safety)
    for i in range(4):
        cx = corner_x if i < 2 else -corner_x
        cy = corner_y if i % 2 == 0 else -corner_y
        dx = x - cx
        dy = y - cy
        d2 = dx * dx + dy * dy
        if d2 >= corner_cut2:
            continue
        dc = math.sqrt(d2)
        gap = dc - corner_radius
        if gap < sphere and dc > 0.0:
            m = repulsion_magnitude(gap, sphere, safety)
            fx += m * dx / dc
            fy += m * dy / dc
    return fx, fy


@njit(cache=True)
def univector(px, py, ux, uy):
    """Unit heading at the robot, which is at (px, py) relative to a point Q, such that it
    arrives at Q moving along the unit vector u: u rotated by 2 phi, phi being the angle
    of the robot round Q measured from -u (the circle through the robot that touches the
    line of u at Q).  Meant for the half-plane behind Q (cos phi >= 0)."""
    d = math.sqrt(px * px + py * py)
    if d <= 0.0:
        return ux, uy
    rx = px / d
    ry = py / d
    c = -(ux * rx + uy * ry)
    s = -ux * ry + uy * rx
    c2 = c * c - s * s
    s2 = 2.0 * c * s
    return ux * c2 - uy * s2, ux * s2 + uy * c2


@njit(cache=True)
def circular_approach(bx, by, ax, ay, approach_radius, circle_radius, behind_distance, ramp,
                      cos_cone):
    """Arrive at the ball (at bx, by) facing the aim point (at ax, ay); a unit-length field.

    u is the unit vector from the ball to the aim point, P the point ``behind_distance``
    behind the ball on the ball-aim line (the field itself: :func:`approach_field`).  A
    ball on the aim point gives the attraction to the ball.
    """
    ux = ax - bx
    uy = ay - by
    lu = math.sqrt(ux * ux + uy * uy)
    if lu <= 0.0:
        return attraction(bx, by, ramp)
    ux /= lu
    uy /= lu
    return approach_field(bx, by, ux, uy, bx - behind_distance * ux, by - behind_distance * uy,
                          approach_radius, circle_radius, ramp, cos_cone)


@njit(cache=True)
def approach_field(bx, by, ux, uy, px, py, approach_radius, circle_radius, ramp, cos_cone):
    """The circular approach of the paper's Fig. 1, a unit-length field: the robot arrives
    at the ball moving along the unit vector (ux, uy).

    (bx, by): robot -> ball; (px, py): robot -> P, the point behind the ball on the line
    of u (the caller computes it, in its own frame and order of operations); phi is the
    angle of the robot round the ball measured from -u (phi = 0: right behind).

    - far (distance to the ball > ``approach_radius``): attraction to P with `ramp`
      (``ramp <= 0``: no fading, unit length right up to P, and +x on P itself);
    - near, inside the cone behind the ball (cos phi >= ``cos_cone``): drive through the
      ball along the circle that touches the ball-aim line at the ball (see
      :func:`univector`), so the push goes towards the aim;
    - near, behind P but outside the cone: the same kind of curve to P, which the robot
      reaches facing along u;
    - near, on the wrong side (ahead of P): circle round the ball the shortest way
      (tangential field), pulled onto the circle of ``circle_radius``, without touching it.
    """
    d = math.sqrt(bx * bx + by * by)
    if d > approach_radius:
        return attraction(px, py, ramp) if ramp > 0.0 else unit(px, py)
    if d <= 0.0:
        return ux, uy
    rx = -bx / d  # unit: ball -> robot
    ry = -by / d
    c = -(ux * rx + uy * ry)  # cos(phi)
    if c >= cos_cone:
        return univector(-bx, -by, ux, uy)
    if -(ux * -px + uy * -py) >= 0.0:  # behind P's perpendicular
        return univector(-px, -py, ux, uy)
    s = -ux * ry + uy * rx  # sin(phi)
    if s >= 0.0:  # turn towards phi = 0: clockwise round the ball when phi > 0
        tx, ty = ry, -rx
    else:
        tx, ty = -ry, rx
    e = (d - circle_radius) / circle_radius
    e = min(1.0, max(-1.0, e))
    return unit(tx - e * rx, ty - e * ry)  # never zero: t is a unit vector across r


@njit(cache=True)
def to_command(fx, fy, current_heading):
    """(heading rad, speed 0..1) of a force: along it, length clipped to 1.

    A zero force keeps the current heading and stops."""
    m = math.sqrt(fx * fx + fy * fy)
    if m <= ZERO_FORCE:
        return current_heading, 0.0
    return atan2(fy, fx), min(1.0, m)


@njit(cache=True)
def facing(heading, dx, dy, cos_threshold):
    """Is the point at (dx, dy) within the angle acos(cos_threshold) of the heading?"""
    d = math.sqrt(dx * dx + dy * dy)
    if d <= 0.0:
        return False
    return (cos(heading) * dx + sin(heading) * dy) >= cos_threshold * d
