"""The Clay motor schemas of antsoccer.behaviors.clay (opponents.md 4.2 and 7)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from antsoccer.behaviors import clay
from antsoccer.sim.fdlibm import cos, sin
from antsoccer.sim.vec import PI, clip_rad, vec


def polar(r, t):
    """A TeamBots vector of length r at angle t (built from its components)."""
    return vec(r * cos(t), r * sin(t))


def rows(*vs):
    a = np.zeros((max(len(vs), 1), 4))
    for i, v in enumerate(vs):
        a[i] = v
    return a, len(vs)


def close(a, b, tol=1e-12):
    return abs(a - b) <= tol


def same_direction(a, b, tol=1e-9):
    return abs(math.remainder(a - b, 2 * PI)) <= tol


# -- constants and Vec2.setr ---------------------------------------------------------------


def test_huge_is_the_widened_float32_literal():
    widened = float(np.float32(99999999999999.0))
    assert clay.HUGE == 100000000376832.0 == widened


def test_jsetr_negative_length_computes_components_before_flipping():
    v = vec(0.3, -0.4)
    out = clay.jsetr(v, -2.0)
    assert out[0] == -2.0 * cos(v[3]) and out[1] == -2.0 * sin(v[3])  # bit for bit
    assert out[2] == 2.0
    assert out[3] == clip_rad(v[3] + PI)


def test_jsetr_on_a_zero_vector_uses_its_stored_angle():
    out = clay.jsetr((0.0, 0.0, 0.0, PI / 2), 1.0)
    assert close(out[0], 0.0) and close(out[1], 1.0)


# -- LinearAttraction ------------------------------------------------------------------------


@pytest.mark.parametrize(
    "r, expected",
    [(0.1, 0.0), (0.19999, 0.0), (0.2, 0.0), (0.25, 0.5), (0.29, 0.9), (0.3, 1.0), (2.0, 1.0)],
)
def test_linear_attraction_zones(r, expected):
    out = clay.linear_attraction(polar(r, 0.7), 0.3, 0.2)
    assert close(out[2], expected, 1e-9)
    if expected > 0:
        assert same_direction(out[3], 0.7)


@pytest.mark.parametrize("r", [1e-6, 0.01, 0.5, 3.0])
def test_linear_attraction_without_zones_is_the_unit_vector(r):
    out = clay.linear_attraction(polar(r, -2.0), 0.0, 0.0)
    assert close(out[2], 1.0)
    assert same_direction(out[3], -2.0)


# -- Avoid and its cap ------------------------------------------------------------------------


def test_avoid_two_at_0_6_in_the_same_direction_give_0_6():
    # sphere 1, safety 0: an obstacle at 0.4 m pushes with 0.6; two of them sum to 1.2,
    # which exceeds 1 and is therefore rescaled to the largest single magnitude, 0.6
    obs, n = rows(polar(0.4, 0.5), polar(0.4, 0.5))
    out = clay.avoid(obs, n, 1.0, 0.0)
    assert close(out[2], 0.6)
    assert same_direction(out[3], 0.5 + PI)  # directly away


def test_avoid_sum_not_above_one_is_left_unchanged():
    obs, n = rows(polar(0.4, 0.0), polar(0.7, PI / 2))  # 0.6 along -x, 0.3 along -y
    out = clay.avoid(obs, n, 1.0, 0.0)
    assert close(out[0], -0.6) and close(out[1], -0.3)
    assert close(out[2], math.hypot(0.6, 0.3))


def test_avoid_cap_can_leave_a_long_sum_long_but_never_above_the_largest_term():
    obs, n = rows(polar(0.1, 0.0), polar(0.5, 0.0))  # 0.9 + 0.5 = 1.4 > 1 -> 0.9
    assert close(clay.avoid(obs, n, 1.0, 0.0)[2], 0.9)


def test_avoid_safety_zone_weighs_huge():
    obs, n = rows(polar(0.1, 1.0))
    out = clay.avoid(obs, n, 1.0, 0.16)
    assert out[2] == pytest.approx(clay.HUGE, rel=1e-15)
    assert same_direction(out[3], 1.0 + PI)
    # two inside: still HUGE (the largest term), pointing away from both
    obs, n = rows(polar(0.1, 0.0), polar(0.05, PI / 2))
    out = clay.avoid(obs, n, 1.0, 0.16)
    assert out[2] == pytest.approx(clay.HUGE, rel=1e-15)
    assert same_direction(out[3], PI + PI / 4, 1e-6)


def test_avoid_ignores_obstacles_beyond_the_sphere_and_empty_lists():
    obs, n = rows(polar(1.0, 0.3), polar(2.0, 1.0))
    assert clay.avoid(obs, n, 1.0, 0.16)[2] == 0.0
    obs, _ = rows()
    assert clay.avoid(obs, 0, 1.0, 0.16)[2] == 0.0


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(st.floats(0.0, 1.5), st.floats(-PI, PI)), max_size=6))
def test_avoid_result_is_the_plain_sum_or_the_largest_magnitude(items):
    obs, n = rows(*[polar(r, t) for r, t in items])
    out = clay.avoid(obs, n, 1.0, 0.16)
    mags = [clay.HUGE if r < 0.16 else (1.0 - r) / 0.84 if r < 1.0 else 0.0
            for r, _ in (obs[i, 2:4] for i in range(n))]
    sx = sum(-m * math.cos(obs[i, 3]) for i, m in enumerate(mags))
    sy = sum(-m * math.sin(obs[i, 3]) for i, m in enumerate(mags))
    plain = math.hypot(sx, sy)
    assume(abs(plain - 1.0) > 1e-6)
    if plain > 1.0:
        assert out[2] == pytest.approx(max(mags), rel=1e-9)
    else:
        assert out[2] == pytest.approx(plain, rel=1e-9, abs=1e-9)


# -- Swirl ------------------------------------------------------------------------------------


def test_swirl_goes_clockwise_when_the_obstacle_is_ccw_of_the_reference():
    ref = polar(1.0, 0.0)
    out = clay.swirl_vv(polar(0.25, 0.3), ref, 0.5, 0.0)  # delta = -0.3 < 0
    assert same_direction(out[3], 0.3 - PI / 2)
    assert close(out[2], (0.5 - 0.25) / 0.5)
    out = clay.swirl_vv(polar(0.25, -0.3), ref, 0.5, 0.0)  # delta = +0.3
    assert same_direction(out[3], -0.3 + PI / 2)


def test_swirl_delta_zero_goes_counter_clockwise():
    out = clay.swirl_vv(polar(0.25, 1.0), polar(2.0, 1.0), 0.5, 0.0)
    assert same_direction(out[3], 1.0 + PI / 2)


@pytest.mark.parametrize("off, passes", [(0.0, True), (1.5, True), (-1.5, True),
                                         (1.6, False), (-1.6, False), (3.0, False)])
def test_swirl_acts_only_within_90_degrees_of_the_reference(off, passes):
    out = clay.swirl_vv(polar(0.1, 0.4 + off), polar(1.0, 0.4), 0.5, 0.0)
    assert (out[2] > 0.0) == passes


def test_swirl_magnitudes():
    ref = polar(1.0, 0.0)
    assert close(clay.swirl_vv(polar(0.05, 0.2), ref, 0.5, 0.1)[2], 1.0)  # inside safety
    assert close(clay.swirl_vv(polar(0.3, 0.2), ref, 0.5, 0.1)[2], 0.5)
    assert clay.swirl_vv(polar(0.6, 0.2), ref, 0.5, 0.1)[2] == 0.0


def test_swirl_vav_sets_the_sum_to_the_largest_magnitude():
    ref = polar(1.0, 0.0)
    obs, n = rows(polar(0.25, 0.3), polar(0.4, 0.2), polar(0.1, 3.0))  # the last fails
    out = clay.swirl_vav(obs, n, ref, 0.5, 0.0)
    assert close(out[2], 0.5)  # max of 0.5 and 0.2, whatever the sum's length
    a = clay.swirl_vv(polar(0.25, 0.3), ref, 0.5, 0.0)
    b = clay.swirl_vv(polar(0.4, 0.2), ref, 0.5, 0.0)
    assert same_direction(out[3], math.atan2(a[1] + b[1], a[0] + b[0]))
    obs, n = rows(polar(0.1, 3.0))
    assert clay.swirl_vav(obs, n, ref, 0.5, 0.0)[2] == 0.0


# -- weighted sum, averages, closest ---------------------------------------------------------


def test_static_weighted_sum_has_no_normalisation():
    a = polar(1.0, 0.0)
    b = polar(1.0, PI / 2)
    out = clay.weighted_sum2(0.8, a, 1.2, b)
    assert close(out[0], 0.8) and close(out[1], 1.2)
    out = clay.weighted_sum3(1.0, a, 1.0, a, 1.0, a)
    assert close(out[2], 3.0)


def test_average_vv_is_the_midpoint():
    out = clay.average_vv(vec(-1.0, 0.2), vec(0.4, 0.6))
    assert close(out[0], -0.3) and close(out[1], 0.4)


def test_average_va_and_closest_va():
    obs, n = rows(vec(1.0, 0.0), vec(0.0, 0.5), vec(-0.5, 0.0), vec(0.5, 0.0))
    avg = clay.average_va(obs, n)
    assert close(avg[0], 0.25) and close(avg[1], 0.125)
    c = clay.closest_va(obs, n)
    assert (c[0], c[1]) == (0.0, 0.5)  # the first of the three at 0.5 wins
    empty, _ = rows()
    assert clay.closest_va(empty, 0) == clay.ZERO
    assert clay.average_va(empty, 0) == clay.ZERO
