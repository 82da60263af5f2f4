"""Drawing recorded frames with Pillow: field, goals, corner pieces, robots, ball, score.

The viewer only reads recordings; it never steps physics.  Coordinates: the field's
centre is the image centre, x to the right (East), y up (North).

Overlays (``frame(t, overlays=("grid", "actions", "vectors", "roles"))``), the same as the
web page's (:mod:`antsoccer.viewer.labels` holds their names and colours):

- ``grid``: the learner's GD grid (3 x 3 when no side learns), the ball's cell shaded in
  the colour of the team with more robots in it (grey when equal), the head count;
- ``actions``: each learning robot's current action (ring and label in the action's
  colour) and its state (cell, closest, dominance);
- ``vectors``: the commanded heading and speed of every robot (the force-field vector it
  follows; needs the recording's ``commands``), an arrow of 0.25 m at full speed;
- ``roles``: MarketTeam's roles (ring and label).
"""

from __future__ import annotations

import math

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from antsoccer.errors import ConfigError
from antsoccer.recording import Recording
from antsoccer.viewer import labels as LB

WEST_COLOUR = (40, 110, 230)
EAST_COLOUR = (235, 190, 30)
BALL_COLOUR = (255, 120, 20)
GRASS = (34, 120, 52)
LINES = (235, 245, 235)


class FieldPainter:
    """Maps field metres to pixels for one recording's field and draws frames."""

    def __init__(self, rec: Recording, width: int = 640, margin: float = 0.12):
        f = rec.meta["config"]["field"]
        self.rec = rec
        self.L = float(f["half_length"])
        self.W = float(f["half_width"])
        self.G = float(f["goal_half_width"])
        self.corner = (self.L + float(f["corner_offset_x"]), self.W + float(f["corner_offset_y"]),
                       float(f["corner_radius"]))
        self.R = float(rec.meta["config"]["robot"]["radius"])
        self.margin = margin
        self.scale = width / (2 * (self.L + margin))
        self.width = width
        self.height = int(round(2 * (self.W + margin) * self.scale)) + 28  # + score band
        self.font = ImageFont.load_default()
        try:  # overlays' labels: a scalable font where Pillow has one (>= 10.1)
            self.label_font = ImageFont.load_default(size=max(10, round(width / 64)))
        except TypeError:
            self.label_font = self.font
        self._background = self._draw_background()
        self.infos = LB.side_infos(rec.meta)
        self.learner = LB.learner_side(self.infos)
        self.grid = (self.infos[self.learner]["grid"] if self.learner is not None else [3, 3])

    def px(self, x: float, y: float) -> tuple[float, float]:
        return ((x + self.L + self.margin) * self.scale,
                28 + (self.W + self.margin - y) * self.scale)

    def _draw_background(self) -> Image.Image:
        img = Image.new("RGB", (self.width, self.height), (20, 60, 30))
        d = ImageDraw.Draw(img)
        x0, y0 = self.px(-self.L, self.W)
        x1, y1 = self.px(self.L, -self.W)
        d.rectangle([x0, y0, x1, y1], fill=GRASS, outline=LINES, width=2)
        cx, cy = self.px(0, 0)
        d.line([cx, y0, cx, y1], fill=LINES, width=1)
        r = 0.25 * self.scale
        d.ellipse([cx - r, cy - r, cx + r, cy + r], outline=LINES, width=1)
        for side in (-1, 1):
            gx0, gy0 = self.px(side * self.L, self.G)
            gx1, gy1 = self.px(side * (self.L + 0.06), -self.G)
            d.rectangle([min(gx0, gx1), gy0, max(gx0, gx1), gy1],
                        fill=WEST_COLOUR if side < 0 else EAST_COLOUR)
        # the corner pieces: discs that cut each corner (drawn clipped to the field)
        mask = Image.new("L", img.size, 0)
        md = ImageDraw.Draw(mask)
        ccx, ccy, cr = self.corner
        for sx in (-1, 1):
            for sy in (-1, 1):
                ax, ay = self.px(sx * ccx - cr, sy * ccy + cr)
                bx, by = self.px(sx * ccx + cr, sy * ccy - cr)
                md.ellipse([ax, ay, bx, by], fill=255)
        field_mask = Image.new("L", img.size, 0)
        ImageDraw.Draw(field_mask).rectangle([x0, y0, x1, y1], fill=255)
        mask = Image.fromarray(np.minimum(np.asarray(mask), np.asarray(field_mask)))
        img.paste((70, 90, 70), mask=mask)
        return img

    def frame(self, t: int, trail: int = 0, labels=None, overlays=()) -> Image.Image:
        """The picture of tick t; `trail` ticks of ball trail; labels: optional per-robot text;
        overlays: any of :data:`antsoccer.viewer.labels.OVERLAYS`."""
        overlays = check_overlays(overlays)
        rec = self.rec
        img = self._background.copy()
        if "grid" in overlays:
            img = self._grid_layer(img, t)
        d = ImageDraw.Draw(img)
        if trail:
            pts = [self.px(*rec.ball[s]) for s in range(max(0, t - trail), t + 1)]
            if len(pts) > 1:
                d.line(pts, fill=(255, 200, 150), width=1)
        n_west = rec.n_west
        players = rec.meta.get("players", [])
        rr = self.R * self.scale
        if "vectors" in overlays and rec.commands is not None:
            for k in range(rec.robots.shape[1]):
                self._arrow(d, rec.robots[t, k], rec.commands[t, k])
        for k in range(rec.robots.shape[1]):
            x, y, h = (float(v) for v in rec.robots[t, k])
            cx, cy = self.px(x, y)
            colour = WEST_COLOUR if k < n_west else EAST_COLOUR
            d.ellipse([cx - rr, cy - rr, cx + rr, cy + rr], fill=colour, outline=(0, 0, 0))
            d.line([cx, cy, cx + rr * 1.4 * math.cos(h), cy - rr * 1.4 * math.sin(h)],
                   fill=(0, 0, 0), width=2)
            text = str(players[k]) if k < len(players) else ""
            if labels is not None and labels[k]:
                text = f"{text} {labels[k]}"
            tag = self._tag(k, t, overlays)
            if tag is not None:
                ring, words = tag
                d.ellipse([cx - rr - 3, cy - rr - 3, cx + rr + 3, cy + rr + 3], outline=ring,
                          width=2)
                d.text((cx, cy + rr + 4), words, fill=ring, font=self.label_font, anchor="ma",
                       stroke_width=2, stroke_fill=(0, 0, 0))
            d.text((cx + rr + 1, cy - rr - 10), text, fill=(255, 255, 255), font=self.font)
        bx, by = self.px(*rec.ball[t])
        br = max(0.02 * self.scale, 2.5)
        d.ellipse([bx - br, by - br, bx + br, by + br], fill=BALL_COLOUR, outline=(0, 0, 0))
        west, east = rec.meta["teams"]
        ws, es = (int(v) for v in rec.score[t])
        seconds = t * rec.dt
        head = f"{west} {ws} - {es} {east}    {int(seconds // 60)}:{seconds % 60:04.1f}"
        d.rectangle([0, 0, self.width, 26], fill=(15, 15, 15))
        d.text((8, 7), head, fill=(255, 255, 255), font=self.font)
        return img

    # -- overlays --
    def _tag(self, k: int, t: int, overlays) -> tuple[tuple, str] | None:
        """(ring colour, text) of robot k's label overlay, or None."""
        side = 0 if k < self.rec.n_west else 1
        info = self.infos[side]
        a0, a1 = (int(v) for v in self.rec.aux[t, k])
        if info["kind"] == "braitenberg" and "actions" in overlays:
            if not 0 <= a0 < len(LB.ACTION_SHORT):
                return None
            rows, cols = info["grid"]
            text = LB.ACTION_SHORT[a0]
            if a0 != 5:
                text += " " + LB.state_text(a1, rows, cols)
            return LB.ACTION_COLOURS[a0], text
        if info["kind"] == "market" and "roles" in overlays:
            roles = info["roles"]
            if not 0 <= a0 < len(roles):
                return None
            return LB.ROLE_COLOURS[a0 % len(LB.ROLE_COLOURS)], roles[a0]
        return None

    def _arrow(self, d, robot, command) -> None:
        x, y = float(robot[0]), float(robot[1])
        h, v = float(command[0]), float(command[1])
        if not (math.isfinite(h) and math.isfinite(v)) or v <= 1e-3:
            return
        length = 0.25 * min(v, 1.0)
        x0, y0 = self.px(x, y)
        x1, y1 = self.px(x + length * math.cos(h), y + length * math.sin(h))
        d.line([x0, y0, x1, y1], fill=VECTOR_COLOUR, width=2)
        ah = max(4.0, 0.03 * self.scale)
        ang = math.atan2(y1 - y0, x1 - x0)
        for da in (2.6, -2.6):
            d.line([x1, y1, x1 + ah * math.cos(ang + da), y1 + ah * math.sin(ang + da)],
                   fill=VECTOR_COLOUR, width=2)

    def _grid_layer(self, img: Image.Image, t: int) -> Image.Image:
        rec = self.rec
        rows, cols = self.grid
        L, W = self.L, self.W
        layer = Image.new("RGBA", img.size, (0, 0, 0, 0))
        d = ImageDraw.Draw(layer)
        bx, by = (float(v) for v in rec.ball[t])
        r, c = LB.cell_of(bx, by, L, W, rows, cols)
        counts = [0, 0]
        for k in range(rec.robots.shape[1]):
            rk = LB.cell_of(float(rec.robots[t, k, 0]), float(rec.robots[t, k, 1]), L, W,
                            rows, cols)
            if rk == (r, c):
                counts[0 if k < rec.n_west else 1] += 1
        shade = (WEST_COLOUR if counts[0] > counts[1] else EAST_COLOUR
                 if counts[1] > counts[0] else (230, 230, 230))
        x0, y0 = self.px(-L + 2 * L * c / cols, -W + 2 * W * (r + 1) / rows)
        x1, y1 = self.px(-L + 2 * L * (c + 1) / cols, -W + 2 * W * r / rows)
        d.rectangle([x0, y0, x1, y1], fill=shade + (90,), outline=shade + (255,), width=2)
        for i in range(1, cols):
            gx, gy0 = self.px(-L + 2 * L * i / cols, W)
            _, gy1 = self.px(0, -W)
            d.line([gx, gy0, gx, gy1], fill=(255, 255, 255, 150), width=1)
        for j in range(1, rows):
            gx0, gy = self.px(-L, -W + 2 * W * j / rows)
            gx1, _ = self.px(L, 0)
            d.line([gx0, gy, gx1, gy], fill=(255, 255, 255, 150), width=1)
        text = f"W {counts[0]} : {counts[1]} E"
        if self.learner is not None:
            text = (f"cell {LB.own_cell_index(r, c, rows, cols, self.learner)}  "
                    + text)
        d.text((x0 + 4, y0 + 3), text, fill=(255, 255, 255, 255), font=self.label_font,
               stroke_width=2, stroke_fill=(0, 0, 0, 255))
        return Image.alpha_composite(img.convert("RGBA"), layer).convert("RGB")


VECTOR_COLOUR = (255, 255, 120)


def check_overlays(overlays) -> tuple[str, ...]:
    """The overlay names as a tuple (a comma-separated string works too); unknown names are
    a :class:`~antsoccer.errors.ConfigError`."""
    if isinstance(overlays, str):
        overlays = [o for o in overlays.split(",") if o.strip()]
    names = tuple(str(o).strip().lower() for o in overlays or ())
    if "all" in names:
        return LB.OVERLAYS
    bad = [o for o in names if o not in LB.OVERLAYS]
    if bad:
        raise ConfigError(f"unknown overlay {bad[0]!r}; choose from {', '.join(LB.OVERLAYS)} "
                          "(comma-separated) or all")
    return names
