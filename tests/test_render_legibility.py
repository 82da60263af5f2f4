"""Renders a reader can read: the header grows with the width, the robots' words never
collide, the learner's grid does not look like a field marking, and a colour key names what
is drawn (checked on the painter's placed boxes and on pixels)."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from antsoccer.viewer import labels as LB
from antsoccer.viewer.draw import (
    BALL_COLOUR,
    EAST_COLOUR,
    GRID_COLOUR,
    LINES,
    WEST_COLOUR,
    FieldPainter,
)
from antsoccer.viewer.sample import synthetic_recording


@pytest.fixture(scope="module")
def bunched():
    """All ten robots within 0.25 m of the ball: the worst case for labels."""
    rec = synthetic_recording(seconds=3.0, seed=2)
    rng = np.random.default_rng(1)
    n = rec.robots.shape[1]
    rec.robots[:, :, 0] = rec.ball[:, None, 0] + rng.uniform(-0.25, 0.25, (1, n))
    rec.robots[:, :, 1] = rec.ball[:, None, 1] + rng.uniform(-0.25, 0.25, (1, n))
    return rec


def near(img: Image.Image, colour, tol: int = 12) -> np.ndarray:
    a = np.asarray(img.convert("RGB")).astype(int)
    return np.all(np.abs(a - np.array(colour)) <= tol, axis=-1)


def text_height(painter: FieldPainter, text="braitenberg 0 - 0 market") -> int:
    box = painter.font.getbbox(text)
    return box[3] - box[1]


def test_header_scales_with_the_width(bunched):
    small, big = FieldPainter(bunched, 480), FieldPainter(bunched, 1600)
    assert big.band > 2.5 * small.band
    assert text_height(big) > 2 * text_height(small)


def overlaps(a, b) -> bool:
    return a[0] < b[2] and a[2] > b[0] and a[1] < b[3] and a[3] > b[1]


@pytest.mark.parametrize("width", [480, 800, 1400])
def test_words_collide_with_no_word_and_no_robot(bunched, width):
    p = FieldPainter(bunched, width)
    rr = p.R * p.scale
    for t in (0, 20, 40):
        p.frame(t, overlays=("actions", "roles"))
        boxes = [b for _, b in p.placed]
        assert len(boxes) >= 4, "hardly any words were placed"
        assert {w for w, _ in p.placed} <= set(LB.ACTION_SHORT) | set(LB.MARKET_ROLES)
        for i, a in enumerate(boxes):
            assert not any(overlaps(a, b) for b in boxes[i + 1:])
            for k in range(bunched.n_robots):
                cx, cy = p.px(*(float(v) for v in bunched.robots[t, k, :2]))
                assert not overlaps(a, (cx - rr, cy - rr, cx + rr, cy + rr)), (t, k)


def test_grid_is_dashed_and_not_the_field_lines_colour(bunched):
    p = FieldPainter(bunched, 800)
    img = p.frame(0, overlays=("grid",))
    assert near(img, GRID_COLOUR, 25).sum() > 200
    assert near(p.frame(0), GRID_COLOUR, 25).sum() == 0
    # dashed: along the first vertical grid line there are gaps
    gx, _ = p.px(-p.L + 2 * p.L / p.grid[1], 0)
    column = near(img, GRID_COLOUR, 25)[:, int(round(gx)) - 1: int(round(gx)) + 2].any(axis=1)
    y0, y1 = int(p.px(0, p.W)[1]) + 5, int(p.px(0, -p.W)[1]) - 5
    assert 0.3 < column[y0:y1].mean() < 0.9
    assert np.abs(np.array(GRID_COLOUR) - np.array(LINES)).max() > 60


def test_colour_key_names_teams_ball_and_overlays(bunched):
    p = FieldPainter(bunched, 800)
    names = [n for _, _, n in p.key_entries(("actions", "roles", "vectors", "grid"))]
    assert names[:3] == ["West braitenberg", "East market", "ball"]
    assert "attack" in names and "attacker" in names and "force vector" in names
    assert "learner's grid" in names and "actions:" in names and "roles:" in names
    assert [n for _, _, n in p.key_entries(())] == names[:3]
    img = p.frame(0, overlays=("actions", "roles", "vectors", "grid"))
    key = img.crop((0, p.band + p.field_h, p.width, p.height))
    for colour in (WEST_COLOUR, EAST_COLOUR, BALL_COLOUR, LB.ACTION_COLOURS[0]):
        assert near(key, colour, 20).sum() > 5, colour
    assert img.size == (p.width, p.height)
