"""Force fields: shapes and units of the learning team's motion primitives."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from antsoccer.behaviors import fields as F

L, W, G = 1.37, 0.7625, 0.25
CX, CY, CR = 2.047, 1.4396, 1.0


def norm(v):
    return math.hypot(v[0], v[1])


def test_attraction_is_unit_outside_the_ramp_and_linear_inside():
    assert norm(F.attraction(1.0, 0.0, 0.1)) == pytest.approx(1.0)
    assert norm(F.attraction(0.0, -3.0, 0.1)) == pytest.approx(1.0)
    fx, fy = F.attraction(0.05, 0.0, 0.1)
    assert (fx, fy) == pytest.approx((0.5, 0.0))
    assert F.attraction(0.0, 0.0, 0.1) == (0.0, 0.0)
    # direction: towards the point
    fx, fy = F.attraction(-0.3, 0.4, 0.1)
    assert (fx, fy) == pytest.approx((-0.6, 0.8))


@pytest.mark.parametrize("d, expected", [(0.05, 1.0), (0.12, 1.0), (0.21, 0.5), (0.30, 0.0),
                                         (0.5, 0.0)])
def test_repulsion_shape(d, expected):
    # robots: S = 0.30, s = 0.12 (centre distances)
    assert F.repulsion_magnitude(d, 0.30, 0.12) == pytest.approx(expected)
    fx, fy = F.repulsion(d, 0.0, 0.30, 0.12)  # obstacle to the East: pushed West
    assert fx == pytest.approx(-expected)
    assert fy == 0.0


def test_spring_away_pushes_inside_and_pulls_back_beyond():
    assert F.spring_away(0.1, 0.0, 0.45, 0.15)[0] < 0  # ball East, near: pushed West
    assert F.spring_away(0.45, 0.0, 0.45, 0.15)[0] == pytest.approx(0.0)
    assert F.spring_away(0.6, 0.0, 0.45, 0.15)[0] == pytest.approx(0.5)  # pulled back East
    assert F.spring_away(5.0, 0.0, 0.45, 0.15)[0] == pytest.approx(1.0)  # clipped to 1


def test_robots_repulsion_sums():
    vecs = np.array([[0.2, 0.0], [-0.2, 0.0], [0.0, 0.21], [1.0, 1.0]])
    fx, fy = F.robots_repulsion(vecs, 4, 0.30, 0.12)
    assert fx == pytest.approx(0.0, abs=1e-12)  # the two on the x axis cancel
    assert fy == pytest.approx(-0.5)
    assert F.robots_repulsion(vecs, 0, 0.30, 0.12) == (0.0, 0.0)


def test_walls_push_inwards_but_not_in_the_goal_mouth():
    args = (L, W, G, CX, CY, CR, 0.15, 0.06)
    fx, fy = F.walls_repulsion(0.0, W - 0.06, *args)  # touching the North wall
    assert fy == pytest.approx(-1.0)
    assert fx == pytest.approx(0.0)
    fx, fy = F.walls_repulsion(0.0, -W + 0.105, *args)  # halfway into the South sphere
    assert fy == pytest.approx(0.5)
    assert F.walls_repulsion(0.0, 0.0, *args) == (0.0, 0.0)
    # in front of the East goal mouth: no end wall to push back
    assert F.walls_repulsion(L - 0.06, 0.0, *args) == (0.0, 0.0)
    fx, _ = F.walls_repulsion(L - 0.06, 0.4, *args)  # beside the mouth: the wall pushes
    assert fx == pytest.approx(-1.0)
    fx, _ = F.walls_repulsion(-L + 0.06, -0.4, *args)
    assert fx == pytest.approx(1.0)


def test_corner_discs_push_away_from_the_corner():
    args = (L, W, G, CX, CY, CR, 0.15, 0.06)
    # a point near the NE corner cut, inside the sphere of influence of its disc
    x, y = 1.25, 0.65
    fx, fy = F.walls_repulsion(x, y, *args)
    assert fx < 0 and fy < 0


def test_to_command_clips_speed_and_keeps_heading_at_zero_force():
    h, s = F.to_command(3.0, 0.0, 1.0)
    assert h == pytest.approx(0.0) and s == 1.0
    h, s = F.to_command(0.0, 0.5, 0.0)
    assert h == pytest.approx(math.pi / 2) and s == pytest.approx(0.5)
    assert F.to_command(0.0, 0.0, 2.5) == (2.5, 0.0)


def test_facing_threshold():
    c15 = math.cos(math.radians(15))
    assert F.facing(0.0, 1.0, 0.2, c15)  # 11.3 degrees
    assert not F.facing(0.0, 1.0, 0.3, c15)  # 16.7 degrees
    assert F.facing(math.pi, -1.0, 0.0, c15)


APPROACH = (0.30, 0.15, 0.10, 0.10, math.cos(math.radians(20)))


def test_circular_approach_far_heads_for_the_point_behind_the_ball():
    # ball 1 m East, aim further East: point behind = 0.9 m East
    fx, fy = F.circular_approach(1.0, 0.0, 2.0, 0.0, *APPROACH)
    assert (fx, fy) == pytest.approx((1.0, 0.0))
    # ball 1 m North, aim East of the ball: point behind is (-0.1, 1.0)
    fx, fy = F.circular_approach(0.0, 1.0, 1.0, 1.0, *APPROACH)
    assert fx == pytest.approx(-0.1 / math.hypot(0.1, 1.0))


def test_circular_approach_behind_drives_through_the_ball():
    fx, fy = F.circular_approach(0.2, 0.0, 1.0, 0.0, *APPROACH)
    assert (fx, fy) == pytest.approx((1.0, 0.0))


def test_circular_approach_in_front_circles_without_touching():
    # the robot is East of the ball, aim further East: wrong side; on the circle radius
    fx, fy = F.circular_approach(-0.15, 0.01, 1.0, 0.0, *APPROACH)
    # tangential (mostly along y), never towards the ball
    assert abs(fy) > 0.9
    inward = (fx * -0.15 + fy * 0.01) / math.hypot(0.15, 0.01)
    assert abs(inward) < 0.01
    # inside the circle it is pushed outwards as it goes round
    fx, fy = F.circular_approach(-0.08, 0.01, 1.0, 0.0, *APPROACH)
    assert fx * -0.08 + fy * 0.01 < 0


def test_circular_approach_is_unit_and_continuous_at_the_side():
    for ang in np.linspace(-math.pi, math.pi, 73):
        bx, by = -0.2 * math.cos(ang), -0.2 * math.sin(ang)
        v = F.circular_approach(bx, by, bx + 1.0, by, *APPROACH)
        assert norm(v) == pytest.approx(1.0)
    a = F.circular_approach(0.0, -0.15, 1.0, -0.15, *APPROACH)  # exactly beside
    b = F.circular_approach(-1e-6, -0.15, 1.0, -0.15, *APPROACH)
    assert a == pytest.approx(b, abs=1e-4)


def simulate(bx, by, ax, ay, rx, ry, heading=0.0, steps=400):
    """Follow the field with the robot's kinematics (turn <= 0.314 rad/tick, 0.015 m/tick)
    towards a fixed ball; return (position, heading) at first contact (or at the end)."""
    for _ in range(steps):
        v = F.circular_approach(bx - rx, by - ry, ax - rx, ay - ry, *APPROACH)
        h, s = F.to_command(v[0], v[1], heading)
        turn = (h - heading + math.pi) % (2 * math.pi) - math.pi
        heading += max(-0.314, min(0.314, turn))
        rx += 0.015 * s * math.cos(heading)
        ry += 0.015 * s * math.sin(heading)
        if math.hypot(bx - rx, by - ry) < 0.06:
            return rx, ry, heading, True
    return rx, ry, heading, False


@pytest.mark.parametrize("start", [(-0.5, 0.0), (0.5, 0.0), (0.4, 0.3), (0.0, -0.5),
                                   (0.2, 0.05), (-0.3, 0.4)])
def test_circular_approach_arrives_facing_the_aim_point(start):
    """From any side, the robot reaches the ball heading within ~25 degrees of the aim."""
    rx, ry, h, hit = simulate(0.0, 0.0, 1.0, 0.0, *start)
    assert hit
    err = abs((h + math.pi) % (2 * math.pi) - math.pi)
    assert err < math.radians(25)


def _repulsion_plain(dx, dy, sphere, safety):
    """repulsion as specified, every root taken (no pre-test)."""
    d = math.sqrt(dx * dx + dy * dy)
    if d <= 0.0 or d >= sphere:
        return 0.0, 0.0
    m = F.repulsion_magnitude(d, sphere, safety)
    return -m * dx / d, -m * dy / d


def _walls_plain(x, y, sphere, safety):
    fx = 0.0
    fy = 0.0
    if abs(y) >= G:
        fx -= F.repulsion_magnitude(L - x, sphere, safety)
        fx += F.repulsion_magnitude(x + L, sphere, safety)
    fy -= F.repulsion_magnitude(W - y, sphere, safety)
    fy += F.repulsion_magnitude(y + W, sphere, safety)
    for i in range(4):
        cx = CX if i < 2 else -CX
        cy = CY if i % 2 == 0 else -CY
        dx, dy = x - cx, y - cy
        dc = math.sqrt(dx * dx + dy * dy)
        gap = dc - CR
        if gap < sphere and dc > 0.0:
            m = F.repulsion_magnitude(gap, sphere, safety)
            fx += m * dx / dc
            fy += m * dy / dc
    return fx, fy


@given(st.floats(-2.0, 2.0), st.floats(-2.0, 2.0), st.sampled_from([0.3, 0.15, 0.45]))
@settings(max_examples=300, deadline=None)
def test_pretests_change_no_force(x, y, sphere):
    """The squared-distance pre-tests that skip roots give exactly the plain fields, also
    at the sphere's edge (the points scaled onto it)."""
    for px, py in ((x, y), (sphere * x / max(math.hypot(x, y), 1e-300),
                            sphere * y / max(math.hypot(x, y), 1e-300))):
        assert F.repulsion(px, py, sphere, 0.1) == _repulsion_plain(px, py, sphere, 0.1)
    assert F.walls_repulsion(x, y, L, W, G, CX, CY, CR, sphere, 0.05) == _walls_plain(
        x, y, sphere, 0.05)


# -- the variants MarketTeam steers by ---------------------------------------------------


def test_weighted_repulsion_pushes_along_the_away_vector_by_gain():
    # the point 0.21 m East of the robot: away vector (-0.21, 0); halfway in: magnitude 0.5
    fx, fy = F.weighted_repulsion(-0.21, 0.0, 0.30, 0.12, 2.0)
    assert (fx, fy) == pytest.approx((-1.0, 0.0))  # gain 2 x 0.5, towards -x
    assert F.weighted_repulsion(-0.21, 0.0, 0.30, 0.12, 1.0) == pytest.approx(
        F.repulsion(0.21, 0.0, 0.30, 0.12))  # the same field as the learning team's
    assert F.weighted_repulsion(0.30, 0.0, 0.30, 0.12, 1.0) == (0.0, 0.0)  # at S: none
    assert F.weighted_repulsion(0.0, 0.0, 0.30, 0.12, 1.0) == (0.0, 0.0)  # no direction


def test_walls_field_is_walls_repulsion_with_the_corner_cut_given():
    args = (L, W, G, CX, CY, CR, 0.15, 0.06)
    x, y = 1.25, 0.65  # in a corner disc's sphere
    reach = CR + 0.15
    assert F.walls_field(x, y, *args, reach * reach * 1.1) == F.walls_repulsion(x, y, *args)
    fx, fy = F.walls_field(x, y, *args, 0.0)  # every corner cut off: only the walls push
    assert (fx, fy) == (-F.repulsion_magnitude(L - x, 0.15, 0.06),
                        -F.repulsion_magnitude(W - y, 0.15, 0.06))
    assert (fx, fy) != F.walls_repulsion(x, y, *args)


def test_approach_field_with_u_and_p_given():
    u = (1.0, 0.0)
    # the same field as circular_approach when P is computed the same way
    for bx, by in ((1.0, 0.3), (0.2, 0.01), (-0.15, 0.05), (0.05, -0.12)):
        want = F.circular_approach(bx, by, bx + 1.0, by, *APPROACH)
        got = F.approach_field(bx, by, *u, bx - 0.10, by, 0.30, 0.15, 0.10, APPROACH[4])
        assert got == want
    # ramp 0: far from the ball the pull to P does not fade, and is +x on P itself
    fx, fy = F.approach_field(1.0, 0.0, *u, 0.05, 0.0, 0.30, 0.15, 0.0, APPROACH[4])
    assert (fx, fy) == (1.0, 0.0)
    assert F.approach_field(1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.30, 0.15, 0.0, 0.9) == (1.0, 0.0)
    assert F.approach_field(1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.30, 0.15, 0.1, 0.9) == (0.0, 0.0)
    assert F.unit(0.0, 0.0) == (1.0, 0.0) and F.unit(0.0, -2.0) == (0.0, -1.0)
