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

The header (score and clock) scales with the width; the robots' words are placed where they
overlap no robot and no other word (left out when there is no room: the ring's colour still
tells); grid lines are dashed and cyan, unlike the solid white field markings; a colour key
along the bottom names the teams, the ball and whatever the overlays draw.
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
GRID_COLOUR = (90, 220, 255)  # dashed: never mistaken for the solid white field lines


class FieldPainter:
    """Maps field metres to pixels for one recording's field and draws frames."""

    def __init__(self, rec: Recording, width: int = 640, margin: float = 0.12,
                 overlays=LB.OVERLAYS):
        """`overlays`: those the frames will draw (the colour key's rows are sized for
        them; a frame may draw fewer)."""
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
        self.band = max(26, round(width / 24))  #: px: the header band, scaled with the width
        self.key_row = max(18, round(width / 40))  #: px: one row of the colour key
        self.key_font = _font(max(9, round(self.key_row * 0.6)))
        self.field_h = int(round(2 * (self.W + margin) * self.scale))
        self.font = _font(round(self.band * 0.55))
        self.label_font = _font(max(10, round(width / 64)))
        self.infos = LB.side_infos(rec.meta)
        # the key's rows: as many as the key of `overlays` needs at this width
        self.key_band = self.key_row * (1 + max(r for r, _, _ in self._key_layout(
            self.key_entries(overlays))))
        self.height = self.band + self.field_h + self.key_band
        self._background = self._draw_background()
        self.learner = LB.learner_side(self.infos)
        self.grid = (self.infos[self.learner]["grid"] if self.learner is not None else [3, 3])

    def px(self, x: float, y: float) -> tuple[float, float]:
        return ((x + self.L + self.margin) * self.scale,
                self.band + (self.W + self.margin - y) * self.scale)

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

    def frame(self, t: int, trail: int = 0, labels=None, overlays=(),
              clock_s: float | None = None) -> Image.Image:
        """The picture of tick t; `trail` ticks of ball trail; labels: optional per-robot text;
        overlays: any of :data:`antsoccer.viewer.labels.OVERLAYS`; clock_s: the clock shown
        (default t * dt)."""
        overlays = check_overlays(overlays)
        rec = self.rec
        img = self._background.copy()
        self.placed: list[tuple[str, tuple]] = []  #: (word, box) drawn in the last frame
        taken: list[tuple] = []  # boxes (x0, y0, x1, y1) no word may overlap
        if "grid" in overlays:
            img = self._grid_layer(img, t, taken)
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
        words = []
        number_font = _font(max(8, round(rr * 1.15)))
        for k in range(rec.robots.shape[1]):
            x, y, h = (float(v) for v in rec.robots[t, k])
            cx, cy = self.px(x, y)
            taken.append((cx - rr - 3, cy - rr - 3, cx + rr + 3, cy + rr + 3))
            colour = WEST_COLOUR if k < n_west else EAST_COLOUR
            d.ellipse([cx - rr, cy - rr, cx + rr, cy + rr], fill=colour, outline=(0, 0, 0))
            # the heading tick, from inside the rim outwards (clear of the number)
            c, sn = math.cos(h), math.sin(h)
            d.line([cx + rr * 0.6 * c, cy - rr * 0.6 * sn, cx + rr * 1.45 * c,
                    cy - rr * 1.45 * sn], fill=(0, 0, 0), width=2)
            if rr >= 5 and k < len(players):  # the player number inside the disc
                d.text((cx, cy), str(players[k]), font=number_font, anchor="mm",
                       fill=(255, 255, 255) if k < n_west else (20, 20, 20))
            tag = self._tag(k, t, overlays)
            if tag is not None:
                ring, text = tag
                d.ellipse([cx - rr - 3, cy - rr - 3, cx + rr + 3, cy + rr + 3], outline=ring,
                          width=2)
                words.append((cx, cy, text, ring))
            if labels is not None and labels[k]:
                words.append((cx, cy, str(labels[k]), (255, 255, 255)))
        for cx, cy, text, colour in words:
            self._place(d, cx, cy, rr, text, colour, taken)
        bx, by = self.px(*rec.ball[t])
        br = max(0.02 * self.scale, 2.5)
        d.ellipse([bx - br, by - br, bx + br, by + br], fill=BALL_COLOUR, outline=(0, 0, 0))
        west, east = rec.meta["teams"]
        ws, es = (int(v) for v in rec.score[t])
        seconds = t * rec.dt if clock_s is None else float(clock_s)
        self.header(img, f"{west} {ws} - {es} {east}    "
                         f"{int(seconds // 60)}:{seconds % 60:04.1f}")
        self._key(d, overlays)
        return img

    def header(self, img: Image.Image, text: str) -> None:
        """The dark band at the top with `text` (score, clock) in a font scaled with it."""
        d = ImageDraw.Draw(img)
        d.rectangle([0, 0, self.width, self.band - 1], fill=(15, 15, 15))
        d.text((max(8, self.band // 3), self.band // 2), text, fill=(255, 255, 255),
               font=self.font, anchor="lm")

    def _place(self, d, cx, cy, rr, text, colour, taken) -> bool:
        """Draw `text` near (cx, cy) where it overlaps nothing in `taken` (and add its box)."""
        x0, y0, x1, y1 = d.textbbox((0, 0), text, font=self.label_font, stroke_width=2)
        w, h = x1 - x0 + 2, y1 - y0 + 2
        gap = rr + 4 + h / 2
        spots = ((0, gap), (0, -gap), (rr + 4 + w / 2, 0), (-(rr + 4 + w / 2), 0),
                 (0, gap + h), (0, -gap - h), (rr + w / 2, gap), (-(rr + w / 2), gap),
                 (rr + w / 2, -gap), (-(rr + w / 2), -gap))
        top, bottom = self.band, self.band + self.field_h
        for dx, dy in spots:
            box = (cx + dx - w / 2, cy + dy - h / 2, cx + dx + w / 2, cy + dy + h / 2)
            if box[1] < top or box[3] > bottom or box[0] < 0 or box[2] > self.width:
                continue
            if any(box[0] < b[2] and box[2] > b[0] and box[1] < b[3] and box[3] > b[1]
                   for b in taken):
                continue
            taken.append(box)
            d.text((cx + dx, cy + dy), text, fill=colour, font=self.label_font, anchor="mm",
                   stroke_width=2, stroke_fill=(0, 0, 0))
            self.placed.append((text, box))
            return True
        return False

    def key_entries(self, overlays=()) -> list[tuple[str, tuple, str]]:
        """The colour key of a frame: (kind "disc"|"ring"|"arrow"|"dash"|"text", colour,
        name); "text" entries head a group ("actions:", "roles:")."""
        overlays = check_overlays(overlays)
        west, east = self.rec.meta["teams"]
        out = [("disc", WEST_COLOUR, f"West {west}"), ("disc", EAST_COLOUR, f"East {east}"),
               ("disc", BALL_COLOUR, "ball")]
        kinds = [i["kind"] for i in self.infos]
        if "actions" in overlays and "braitenberg" in kinds:
            out.append(("text", (170, 170, 170), "actions:"))
            out += [("ring", c, n) for c, n in zip(LB.ACTION_COLOURS, LB.ACTION_SHORT)]
        if "roles" in overlays and "market" in kinds:
            side = kinds.index("market")
            roles = self.infos[side]["roles"]
            out.append(("text", (170, 170, 170), "roles:"))
            out += [("ring", LB.ROLE_COLOURS[i % len(LB.ROLE_COLOURS)], r)
                    for i, r in enumerate(roles)]
        if "vectors" in overlays and self.rec.commands is not None:
            out.append(("arrow", VECTOR_COLOUR, "force vector"))
        if "grid" in overlays:
            out.append(("dash", GRID_COLOUR, "learner's grid"))
        return out

    def _key_layout(self, entries) -> list[tuple[int, float, tuple]]:
        """(row, x, entry) of each key entry, wrapped into rows of the image's width."""
        r = max(3, self.key_row * 0.22)

        def width(e):
            tw = self.key_font.getlength(e[2])
            return (tw if e[0] == "text" else 2 * r + 4 + tw) + 12

        out, row, x = [], 0, 8.0
        for i, e in enumerate(entries):
            w = width(e)
            # a group's heading stays on the row of its first entry
            need = w + (width(entries[i + 1]) if e[0] == "text" and i + 1 < len(entries)
                        else 0)
            if x + need > self.width - 4 and x > 8.0:
                row, x = row + 1, 8.0
            out.append((row, x, e))
            x += w
        return out

    def _key(self, d, overlays) -> None:
        """Draw the colour key in the bottom band, wrapped into rows."""
        y0 = self.band + self.field_h
        d.rectangle([0, y0, self.width, self.height], fill=(15, 15, 15))
        r = max(3, self.key_row * 0.22)
        for row, x, (kind, colour, name) in self._key_layout(self.key_entries(overlays)):
            cy = y0 + (row + 0.5) * self.key_row
            if kind == "text":
                d.text((x, cy), name, fill=colour, font=self.key_font, anchor="lm")
                continue
            if kind == "disc":
                d.ellipse([x, cy - r, x + 2 * r, cy + r], fill=colour, outline=(0, 0, 0))
            elif kind == "ring":
                d.ellipse([x, cy - r, x + 2 * r, cy + r], outline=colour, width=2)
            elif kind == "arrow":
                d.line([x, cy, x + 2 * r, cy], fill=colour, width=2)
                d.polygon([(x + 2 * r + 2, cy), (x + 2 * r - 2, cy - 3),
                           (x + 2 * r - 2, cy + 3)], fill=colour)
            else:
                d.line([x, cy, x + r * 0.8, cy], fill=colour, width=2)
                d.line([x + r * 1.2, cy, x + 2 * r, cy], fill=colour, width=2)
            d.text((x + 2 * r + 4, cy), name, fill=(230, 230, 230), font=self.key_font,
                   anchor="lm")

    # -- overlays --
    def _tag(self, k: int, t: int, overlays) -> tuple[tuple, str] | None:
        """(ring colour, text) of robot k's label overlay, or None."""
        side = 0 if k < self.rec.n_west else 1
        info = self.infos[side]
        a0, a1 = (int(v) for v in self.rec.aux[t, k])
        if info["kind"] == "braitenberg" and "actions" in overlays:
            if not 0 <= a0 < len(LB.ACTION_SHORT):
                return None
            # the action's word only: the state in words is too long to sit by a robot
            return LB.ACTION_COLOURS[a0], LB.ACTION_SHORT[a0]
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

    def _grid_layer(self, img: Image.Image, t: int, taken: list | None = None) -> Image.Image:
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
        if rows * cols > 1:  # one cell is the whole field: only the readout tells
            d.rectangle([x0, y0, x1, y1], fill=shade + (90,), outline=shade + (255,), width=2)
        dash = max(6.0, self.scale * 0.05)
        for i in range(1, cols):
            gx, gy0 = self.px(-L + 2 * L * i / cols, W)
            _, gy1 = self.px(0, -W)
            _dashed(d, (gx, gy0), (gx, gy1), GRID_COLOUR + (255,), dash)
        for j in range(1, rows):
            gx0, gy = self.px(-L, -W + 2 * W * j / rows)
            gx1, _ = self.px(L, 0)
            _dashed(d, (gx0, gy), (gx1, gy), GRID_COLOUR + (255,), dash)
        text = f"W {counts[0]} : {counts[1]} E"
        if self.learner is not None:
            text = (f"ball cell {LB.own_cell_index(r, c, rows, cols, self.learner)}  "
                    + text)
        # the readout sits in the margin above the field: it never covers a robot
        fx, fy = self.px(-L, W)
        at = (fx, (self.band + fy) / 2)
        box = d.textbbox(at, text, font=self.label_font, anchor="lm", stroke_width=2)
        d.text(at, text, fill=(255, 255, 255, 255), font=self.label_font, anchor="lm",
               stroke_width=2, stroke_fill=(0, 0, 0, 255))
        if taken is not None:
            taken.append(box)
        return Image.alpha_composite(img.convert("RGBA"), layer).convert("RGB")


VECTOR_COLOUR = (255, 255, 120)


def _font(size: int):
    """Pillow's default font at `size` px (scalable from Pillow 10.1; else the bitmap one)."""
    try:
        return ImageFont.load_default(size=max(6, int(size)))
    except TypeError:
        return ImageFont.load_default()


def _dashed(d, p0, p1, colour, dash: float, width: int = 2) -> None:
    """A dashed line from p0 to p1: dashes of `dash` px with gaps of half that."""
    (x0, y0), (x1, y1) = p0, p1
    length = math.hypot(x1 - x0, y1 - y0)
    if length == 0:
        return
    ux, uy = (x1 - x0) / length, (y1 - y0) / length
    s = 0.0
    while s < length:
        e = min(s + dash, length)
        d.line([x0 + ux * s, y0 + uy * s, x0 + ux * e, y0 + uy * e], fill=colour, width=width)
        s = e + dash / 2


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
