"""Drawing recorded frames with Pillow: field, goals, corner pieces, robots, ball, score.

The viewer only reads recordings; it never steps physics.  Coordinates: the field's
centre is the image centre, x to the right (East), y up (North).
"""

from __future__ import annotations

import math

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from antsoccer.recording import Recording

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
        self._background = self._draw_background()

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

    def frame(self, t: int, trail: int = 0, labels=None) -> Image.Image:
        """The picture of tick t; `trail` ticks of ball trail; labels: optional per-robot text."""
        rec = self.rec
        img = self._background.copy()
        d = ImageDraw.Draw(img)
        if trail:
            pts = [self.px(*rec.ball[s]) for s in range(max(0, t - trail), t + 1)]
            if len(pts) > 1:
                d.line(pts, fill=(255, 200, 150), width=1)
        n_west = rec.n_west
        players = rec.meta.get("players", [])
        rr = self.R * self.scale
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
