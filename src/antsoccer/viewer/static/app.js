/* antsoccer viewer: recorded games (view) and a live game (watch) on an HTML canvas.
 *
 * No build step, no libraries, no network access beyond this page's own server.
 * The displayed tick is exposed as data-tick on <body> and on the field canvas; the
 * state as data-playing, data-speed, data-mode, data-overlays, data-avail, data-ready.
 */
"use strict";
(function () {
  const $ = (id) => document.getElementById(id);
  const COL = { west: "#286ee6", east: "#ebbe1e", ball: "#ff7814", grass: "#227834",
    lines: "#ebf5eb", corner: "#465a46", border: "#143c1e", vector: "#ffff78", grid: "#5adcff" };
  const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16, 32];
  const FLASH_TICKS = 12;
  const MARGIN = 0.12;

  const S = {
    mode: null, labels: null, G: null, cur: 0, playing: false, speed: 1, follow: true,
    overlays: {}, acc: 0, last: null, dirty: true, recordings: [], recId: null,
    live: null, es: null, geom: null, bg: null, robotsKey: "",
  };

  // ---------------------------------------------------------------- data ----------
  function bytes(b64) {
    const s = atob(b64);
    const out = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
    return out.buffer;
  }
  const f32 = (b) => new Float32Array(bytes(b));
  const i16 = (b) => new Int16Array(bytes(b));
  const i32 = (b) => new Int32Array(bytes(b));

  function baseGame(meta, infos, T, N, dt) {
    const cfg = meta.config;
    const f = cfg.field;
    const G = {
      meta, infos, T, N, dt, avail: 0,
      nWest: cfg.west_size, players: meta.players || [],
      teams: meta.teams,
      L: +f.half_length, W: +f.half_width, Gw: +f.goal_half_width,
      cx: +f.half_length + +f.corner_offset_x, cy: +f.half_width + +f.corner_offset_y,
      cr: +f.corner_radius, R: +cfg.robot.radius,
      robots: new Float32Array(T * N * 3), ball: new Float32Array(T * 2),
      score: new Int16Array(T * 2), aux: new Int16Array(T * N * 2), cmd: null,
      table: null, goals: [], learner: null, grid: [3, 3],
    };
    for (const side of [0, 1]) {
      if (infos[side].kind === "braitenberg") { G.learner = side; G.grid = infos[side].grid; break; }
    }
    return G;
  }

  function gameFromRecording(p) {
    const G = baseGame(p.meta, p.infos, p.n_ticks, p.n, p.dt);
    G.robots = f32(p.robots); G.ball = f32(p.ball); G.score = i16(p.score); G.aux = i16(p.aux);
    if (p.commands) G.cmd = f32(p.commands);
    if (p.table) {
      const tb = p.table, SA = tb.S * tb.A, T = G.T;
      const data = new Float32Array(T * SA);
      data.set(f32(tb.initial), 0);
      const ticks = i32(tb.ticks), idx = i32(tb.index), val = f32(tb.value);
      let j = 0;
      for (let t = 1; t < T; t++) {
        data.copyWithin(t * SA, (t - 1) * SA, t * SA);
        while (j < ticks.length && ticks[j] === t) { data[t * SA + idx[j]] = val[j]; j++; }
      }
      G.table = { side: tb.side, S: tb.S, A: tb.A, data };
      G.grid = (p.infos[tb.side] && p.infos[tb.side].grid) || G.grid;
    }
    G.goals = (p.meta.goals || []).map((g) => [g[0], g[1]]);
    G.avail = G.T;
    return G;
  }

  function gameFromInit(init) {
    const G = baseGame(init.meta, init.infos, init.n_ticks, init.n, init.dt);
    G.cmd = new Float32Array(G.T * G.N * 2);
    if (init.table) {
      const tb = init.table, SA = tb.S * tb.A;
      G.table = { side: tb.side, S: tb.S, A: tb.A, data: new Float32Array(G.T * SA),
        initial: Float32Array.from(tb.values) };
    }
    return G;
  }

  function addFrame(G, fr) {
    const t = fr.t, N = G.N;
    if (t < 0 || t >= G.T) return;
    G.robots.set(fr.r, t * N * 3);
    G.ball.set(fr.b, t * 2);
    G.score.set(fr.s, t * 2);
    G.aux.set(fr.a, t * N * 2);
    G.cmd.set(fr.c, t * N * 2);
    if (G.table) {
      const SA = G.table.S * G.table.A, d = G.table.data;
      if (t === 0) d.set(G.table.initial, 0); else d.copyWithin(t * SA, (t - 1) * SA, t * SA);
      if (fr.q) for (const [i, v] of fr.q) d[t * SA + i] = v;
    }
    if (t > 0) {
      const dw = G.score[t * 2] - G.score[t * 2 - 2], de = G.score[t * 2 + 1] - G.score[t * 2 - 1];
      if (dw > 0) G.goals.push([t - 1, "west"]);
      if (de > 0) G.goals.push([t - 1, "east"]);
    }
    G.avail = Math.max(G.avail, t + 1);
  }

  // ------------------------------------------------------------- geometry ----------
  function layout() {
    const G = S.G, cv = $("field");
    if (!G) return;
    const cssW = Math.max(320, cv.clientWidth || cv.parentElement.clientWidth);
    const scale = cssW / (2 * (G.L + MARGIN));
    const cssH = Math.round(2 * (G.W + MARGIN) * scale);
    const dpr = window.devicePixelRatio || 1;
    cv.width = Math.round(cssW * dpr); cv.height = Math.round(cssH * dpr);
    cv.style.height = cssH + "px";
    S.geom = { scale, w: cssW, h: cssH, dpr };
    S.bg = null;
    layoutHeat();
    S.dirty = true;
  }
  const px = (x, y) => [(x + S.G.L + MARGIN) * S.geom.scale, (S.G.W + MARGIN - y) * S.geom.scale];

  function background() {
    const G = S.G, g = S.geom;
    const c = document.createElement("canvas");
    c.width = Math.round(g.w * g.dpr); c.height = Math.round(g.h * g.dpr);
    const d = c.getContext("2d");
    d.scale(g.dpr, g.dpr);
    d.fillStyle = COL.border; d.fillRect(0, 0, g.w, g.h);
    const [x0, y0] = px(-G.L, G.W), [x1, y1] = px(G.L, -G.W);
    d.fillStyle = COL.grass; d.fillRect(x0, y0, x1 - x0, y1 - y0);
    // corner pieces, clipped to the field
    d.save(); d.beginPath(); d.rect(x0, y0, x1 - x0, y1 - y0); d.clip();
    d.fillStyle = COL.corner;
    for (const sx of [-1, 1]) for (const sy of [-1, 1]) {
      const [cx, cy] = px(sx * G.cx, sy * G.cy);
      d.beginPath(); d.arc(cx, cy, G.cr * g.scale, 0, 2 * Math.PI); d.fill();
    }
    d.restore();
    d.strokeStyle = COL.lines; d.lineWidth = 2; d.strokeRect(x0, y0, x1 - x0, y1 - y0);
    const [cx, cy] = px(0, 0);
    d.lineWidth = 1; d.beginPath(); d.moveTo(cx, y0); d.lineTo(cx, y1); d.stroke();
    d.beginPath(); d.arc(cx, cy, 0.25 * g.scale, 0, 2 * Math.PI); d.stroke();
    for (const side of [-1, 1]) {
      const [gx0, gy0] = px(side * G.L, G.Gw), [gx1, gy1] = px(side * (G.L + 0.06), -G.Gw);
      d.fillStyle = side < 0 ? COL.west : COL.east;
      d.fillRect(Math.min(gx0, gx1), gy0, Math.abs(gx1 - gx0), gy1 - gy0);
    }
    return c;
  }

  // ---------------------------------------------------------------- labels ---------
  function cellOf(x, y, rows, cols) {
    const G = S.G;
    let c = Math.floor((x + G.L) / (2 * G.L) * cols), r = Math.floor((y + G.W) / (2 * G.W) * rows);
    c = Math.min(Math.max(c, 0), cols - 1); r = Math.min(Math.max(r, 0), rows - 1);
    return [r, c];
  }
  const ownCell = (r, c, rows, cols, side) =>
    side === 1 ? (rows - 1 - r) * cols + (cols - 1 - c) : r * cols + c;

  /** A state in words: "ball in cell 4 (row 1, col 1); an opponent is nearest; ...". */
  function stateText(s, rows, cols, ranks) {
    if (!(s >= 0 && s < rows * cols * 9 * ranks)) return "-";
    const b = Math.floor(s / ranks), rank = s % ranks;
    const cell = Math.floor(b / 9), cl = Math.floor(b / 3) % 3, dom = b % 3;
    const lb = S.labels;
    return `ball in cell ${cell} (row ${Math.floor(cell / cols)}, col ${cell % cols}); ` +
      `${lb.closest_words[cl]}; ${lb.dominance_words[dom]}` +
      (ranks > 1 ? `; rank ${rank} by distance to the ball` : "");
  }

  /** [colour, label, detail] of robot k at tick t for the enabled overlays, or null. */
  function robotTag(k, t, forTable) {
    const G = S.G, side = k < G.nWest ? 0 : 1, info = G.infos[side], lb = S.labels;
    const a0 = G.aux[(t * G.N + k) * 2], a1 = G.aux[(t * G.N + k) * 2 + 1];
    if (info.kind === "braitenberg" && (forTable || S.overlays.actions)) {
      if (!(a0 >= 0 && a0 < lb.action_short.length)) return null;
      const [rows, cols] = info.grid;
      return [lb.action_colours[a0], lb.action_short[a0],
        a0 === 5 ? "" : stateText(a1, rows, cols, info.ranks || 1)];
    }
    if (info.kind === "market" && (forTable || S.overlays.roles)) {
      const roles = info.roles || lb.roles;
      if (!(a0 >= 0 && a0 < roles.length)) return null;
      return [lb.role_colours[a0 % lb.role_colours.length], roles[a0], ""];
    }
    return null;
  }

  // ---------------------------------------------------------------- drawing --------
  function render() {
    S.dirty = false;
    const G = S.G, cv = $("field");
    if (!G || !S.geom) return;
    const g = S.geom, d = cv.getContext("2d"), t = S.cur, N = G.N;
    if (!S.bg) S.bg = background();
    d.setTransform(1, 0, 0, 1, 0, 0);
    d.drawImage(S.bg, 0, 0);
    d.setTransform(g.dpr, 0, 0, g.dpr, 0, 0);
    if (G.avail === 0) { updateDom(); return; }
    const rr = G.R * g.scale;
    S.gridLabel = null;
    if (S.overlays.grid) drawGrid(d, t);
    if (S.overlays.trail) {
      d.lineWidth = 2;
      const n = 40;
      for (let s = Math.max(1, t - n); s <= t; s++) {
        const [ax, ay] = px(G.ball[(s - 1) * 2], G.ball[(s - 1) * 2 + 1]);
        const [bx, by] = px(G.ball[s * 2], G.ball[s * 2 + 1]);
        if (Math.hypot(bx - ax, by - ay) > 0.2 * g.scale) continue; // a reset, not a path
        d.strokeStyle = `rgba(255,210,160,${(0.15 + 0.85 * (1 - (t - s) / n)).toFixed(3)})`;
        d.beginPath(); d.moveTo(ax, ay); d.lineTo(bx, by); d.stroke();
      }
    }
    if (S.overlays.vectors && G.cmd) {
      for (let k = 0; k < N; k++) {
        const x = G.robots[(t * N + k) * 3], y = G.robots[(t * N + k) * 3 + 1];
        const h = G.cmd[(t * N + k) * 2], v = G.cmd[(t * N + k) * 2 + 1];
        if (!(v > 1e-3)) continue;
        const len = 0.25 * Math.min(v, 1);
        arrow(d, px(x, y), px(x + len * Math.cos(h), y + len * Math.sin(h)), COL.vector);
      }
    }
    const fs = Math.max(9, Math.round(rr * 1.05));
    const tags = [];
    for (let k = 0; k < N; k++) {
      const x = G.robots[(t * N + k) * 3], y = G.robots[(t * N + k) * 3 + 1], h = G.robots[(t * N + k) * 3 + 2];
      const [cx, cy] = px(x, y);
      const tag = robotTag(k, t, false);
      if (tag) {
        d.strokeStyle = tag[0]; d.lineWidth = 3;
        d.beginPath(); d.arc(cx, cy, rr + 3.5, 0, 2 * Math.PI); d.stroke();
      }
      d.fillStyle = k < G.nWest ? COL.west : COL.east;
      d.strokeStyle = "#000"; d.lineWidth = 1.2;
      d.beginPath(); d.arc(cx, cy, rr, 0, 2 * Math.PI); d.fill(); d.stroke();
      d.lineWidth = Math.max(2, rr * 0.22); d.lineCap = "round";
      d.beginPath(); d.moveTo(cx + 0.45 * rr * Math.cos(h), cy - 0.45 * rr * Math.sin(h));
      d.lineTo(cx + 1.45 * rr * Math.cos(h), cy - 1.45 * rr * Math.sin(h)); d.stroke();
      d.lineCap = "butt";
      d.fillStyle = k < G.nWest ? "#fff" : "#111";
      d.font = `bold ${fs}px system-ui, sans-serif`; d.textAlign = "center"; d.textBaseline = "middle";
      d.fillText(String(G.players[k] ?? k), cx - 0.1 * rr * Math.cos(h), cy + 0.1 * rr * Math.sin(h) + 1);
      if (tag) tags.push([cx, cy, tag]);
    }
    placeLabels(d, tags, rr, Math.max(10, Math.round(fs * 0.85)));
    drawGridLabel(d);
    const [bx, by] = px(G.ball[t * 2], G.ball[t * 2 + 1]);
    const br = Math.max(0.02 * g.scale, 3);
    d.fillStyle = COL.ball; d.strokeStyle = "#000"; d.lineWidth = 1;
    d.beginPath(); d.arc(bx, by, br, 0, 2 * Math.PI); d.fill(); d.stroke();
    // score and clock in the top margin
    d.font = `600 ${Math.max(11, Math.round(MARGIN * g.scale * 0.5))}px system-ui, sans-serif`;
    d.textBaseline = "middle"; d.textAlign = "right"; d.fillStyle = "#f0f0f0";
    d.fillText(`${G.teams[0]} ${G.score[t * 2]} - ${G.score[t * 2 + 1]} ${G.teams[1]}   ${clock(t * G.dt)}`,
      g.w - 8, MARGIN * g.scale * 0.5);
    drawHeat(t);
    updateDom();
  }

  /** The robots' action / role words, each put where it overlaps no robot and no other
  label: below the robot, else above, right, left, or further out; left out (the ring's
  colour still tells) when there is no room.  The state's words are in the robots panel. */
  function placeLabels(d, tags, rr, size) {
    d.font = `bold ${size}px system-ui, sans-serif`;
    d.textBaseline = "middle";
    const boxes = tags.map(([x, y]) => [x - rr - 3, y - rr - 3, x + rr + 3, y + rr + 3]);
    const hit = (b) => boxes.some((o) => b[0] < o[2] && b[2] > o[0] && b[1] < o[3] && b[3] > o[1]);
    S.labelBoxes = [];
    for (const [x, y, tag] of tags) {
      const w = d.measureText(tag[1]).width + 4, h = size + 2, gap = rr + 5 + h / 2;
      const spots = [[0, gap], [0, -gap], [rr + 5 + w / 2, 0], [-(rr + 5 + w / 2), 0],
        [0, gap + h], [0, -gap - h], [rr + w / 2, gap], [-(rr + w / 2), gap],
        [rr + w / 2, -gap], [-(rr + w / 2), -gap]];
      for (const [dx, dy] of spots) {
        const b = [x + dx - w / 2, y + dy - h / 2, x + dx + w / 2, y + dy + h / 2];
        if (hit(b)) continue;
        boxes.push(b);
        label(d, tag[1], x + dx, y + dy, tag[0]);
        S.labelBoxes.push({ text: tag[1], box: b.map((v) => Math.round(v * 10) / 10) });
        break;
      }
    }
  }

  function label(d, text, x, y, colour) {
    d.textAlign = "center";
    d.lineWidth = 3; d.strokeStyle = "rgba(0,0,0,0.75)"; d.lineJoin = "round";
    d.strokeText(text, x, y);
    d.fillStyle = colour; d.fillText(text, x, y);
  }

  function arrow(d, [x0, y0], [x1, y1], colour) {
    d.strokeStyle = colour; d.fillStyle = colour; d.lineWidth = 2;
    d.beginPath(); d.moveTo(x0, y0); d.lineTo(x1, y1); d.stroke();
    const a = Math.atan2(y1 - y0, x1 - x0), h = 7;
    d.beginPath(); d.moveTo(x1, y1);
    d.lineTo(x1 - h * Math.cos(a - 0.45), y1 - h * Math.sin(a - 0.45));
    d.lineTo(x1 - h * Math.cos(a + 0.45), y1 - h * Math.sin(a + 0.45));
    d.closePath(); d.fill();
  }

  function drawGrid(d, t) {
    const G = S.G, N = G.N, [rows, cols] = G.grid, L = G.L, W = G.W;
    const [r, c] = cellOf(G.ball[t * 2], G.ball[t * 2 + 1], rows, cols);
    const n = [0, 0];
    for (let k = 0; k < N; k++) {
      const [rk, ck] = cellOf(G.robots[(t * N + k) * 3], G.robots[(t * N + k) * 3 + 1], rows, cols);
      if (rk === r && ck === c) n[k < G.nWest ? 0 : 1]++;
    }
    const shade = n[0] > n[1] ? [40, 110, 230] : n[1] > n[0] ? [235, 190, 30] : [230, 230, 230];
    const [x0, y0] = px(-L + 2 * L * c / cols, -W + 2 * W * (r + 1) / rows);
    const [x1, y1] = px(-L + 2 * L * (c + 1) / cols, -W + 2 * W * r / rows);
    if (rows * cols > 1) {  // one cell is the whole field: only the readout tells
      d.fillStyle = `rgba(${shade},0.30)`; d.fillRect(x0, y0, x1 - x0, y1 - y0);
      d.strokeStyle = `rgb(${shade})`; d.lineWidth = 2; d.strokeRect(x0 + 1, y0 + 1, x1 - x0 - 2, y1 - y0 - 2);
    }
    // dashed cyan: never mistaken for the solid white field markings
    d.strokeStyle = COL.grid; d.lineWidth = 1.5; d.setLineDash([8, 5]);
    for (let i = 1; i < cols; i++) {
      const [gx, gy0] = px(-L + 2 * L * i / cols, W), [, gy1] = px(0, -W);
      d.beginPath(); d.moveTo(gx, gy0); d.lineTo(gx, gy1); d.stroke();
    }
    for (let j = 1; j < rows; j++) {
      const [gx0, gy] = px(-L, -W + 2 * W * j / rows), [gx1] = px(L, 0);
      d.beginPath(); d.moveTo(gx0, gy); d.lineTo(gx1, gy); d.stroke();
    }
    d.setLineDash([]);
    const dom = n[0] > n[1] ? "West" : n[1] > n[0] ? "East" : "equal";
    let text = `W ${n[0]} : ${n[1]} E · ${dom}`;
    if (G.learner !== null) text = `ball cell ${ownCell(r, c, rows, cols, G.learner)} · ` + text;
    S.gridLabel = { text, x: x0, y: y0, x1, y1, up: r === 0 };
  }

  /** The grid's readout, in the margin above the field's left half: it never covers a
  robot (the score and clock take the right half of that margin). */
  function drawGridLabel(d) {
    const g = S.gridLabel;
    if (!g) return;
    const m = MARGIN * S.geom.scale;
    d.font = `600 ${Math.max(10, Math.min(13, Math.round(m * 0.42)))}px system-ui, sans-serif`;
    d.textAlign = "left"; d.textBaseline = "middle";
    const w = d.measureText(g.text).width + 10, h = Math.min(18, m - 4);
    d.fillStyle = "rgba(10,20,14,0.78)"; d.fillRect(4, m / 2 - h / 2, w, h);
    d.fillStyle = "#fff"; d.fillText(g.text, 9, m / 2 + 0.5);
  }

  // ---------------------------------------------------------------- heatmap --------
  const VIRIDIS = [[68, 1, 84], [72, 40, 120], [62, 74, 137], [49, 104, 142], [38, 130, 142],
    [31, 158, 137], [53, 183, 121], [109, 205, 89], [180, 222, 44], [253, 231, 37]];
  function viridis(v) {
    v = Math.min(Math.max(v, 0), 1) * (VIRIDIS.length - 1);
    const i = Math.min(Math.floor(v), VIRIDIS.length - 2), f = v - i;
    const a = VIRIDIS[i], b = VIRIDIS[i + 1];
    return `rgb(${Math.round(a[0] + f * (b[0] - a[0]))},${Math.round(a[1] + f * (b[1] - a[1]))},${Math.round(a[2] + f * (b[2] - a[2]))})`;
  }

  function layoutHeat() {
    const G = S.G, cv = $("heatmap"), panel = $("heat-panel");
    const show = !!(G && G.table && S.overlays.heatmap);
    panel.hidden = !show;
    if (!show) return;
    const [rows, cols] = G.grid;
    const w = Math.max(240, cv.clientWidth || panel.clientWidth - 20);
    const pw = (w - (cols - 1) * 6) / cols, cellH = Math.max(6, Math.min(12, pw / 5 * 0.55));
    const ph = 16 + (G.table.S / (rows * cols)) * cellH;
    const h = Math.round(rows * ph + (rows - 1) * 6 + 14);
    const dpr = window.devicePixelRatio || 1;
    cv.width = Math.round(w * dpr); cv.height = Math.round(h * dpr); cv.style.height = h + "px";
    S.heat = { w, h, pw, ph, cellH, dpr };
    $("heat-side").textContent = `(${G.table.side === 0 ? "West" : "East"}: ${G.teams[G.table.side]}, GD ${rows}x${cols})`;
  }

  function drawHeat(t) {
    const G = S.G;
    if (!G || !G.table || !S.overlays.heatmap || !S.heat) return;
    const cv = $("heatmap"), d = cv.getContext("2d"), H = S.heat, tb = G.table;
    const [rows, cols] = G.grid, A = tb.A, SA = tb.S * A, base = t * SA, data = tb.data;
    d.setTransform(H.dpr, 0, 0, H.dpr, 0, 0);
    d.fillStyle = "#1b211e"; d.fillRect(0, 0, H.w, H.h);
    let vmax = 0.4;
    for (let i = 0; i < SA; i++) vmax = Math.max(vmax, data[base + i]);
    // recent changes: age of the latest change of each entry within FLASH_TICKS
    const age = new Int16Array(SA).fill(-1);
    for (let k = 0; k < FLASH_TICKS && t - k >= 1; k++) {
      const b1 = (t - k) * SA, b0 = (t - k - 1) * SA;
      for (let i = 0; i < SA; i++) if (age[i] < 0 && data[b1 + i] !== data[b0 + i]) age[i] = k;
    }
    // the ball's cell as the learner numbers it
    const [br, bc] = cellOf(G.ball[t * 2], G.ball[t * 2 + 1], rows, cols);
    const ballCell = ownCell(br, bc, rows, cols, tb.side);
    const cw = H.pw / A, per = tb.S / (rows * cols);  // states per cell: 9 x ranks
    const at = (cell, s9, a) => {
      const r = Math.floor(cell / cols), c = cell % cols;
      const x = c * (H.pw + 6), y = (rows - 1 - r) * (H.ph + 6);
      return [x + a * cw, y + 14 + s9 * H.cellH];
    };
    d.textBaseline = "top"; d.textAlign = "left";
    for (let cell = 0; cell < rows * cols; cell++) {
      const [x0, y0] = at(cell, 0, 0);
      d.fillStyle = cell === ballCell ? "#fff" : "#9aa8a0";
      d.font = (cell === ballCell ? "bold " : "") + "10px system-ui, sans-serif";
      d.fillText(`cell ${cell}` + (cell === ballCell ? "  (ball)" : ""), x0, y0 - 13);
      for (let s9 = 0; s9 < per; s9++) for (let a = 0; a < A; a++) {
        const i = (cell * per + s9) * A + a;
        const [x, y] = at(cell, s9, a);
        d.fillStyle = viridis(data[base + i] / vmax);
        d.fillRect(x, y, cw - 1, H.cellH - 1);
      }
      if (cell === ballCell) {
        d.strokeStyle = "#fff"; d.lineWidth = 1;
        d.strokeRect(x0 - 1.5, y0 - 1.5, H.pw + 2, per * H.cellH + 2);
      }
    }
    for (let i = 0; i < SA; i++) {
      if (age[i] < 0) continue;
      const s = Math.floor(i / A), a = i % A, [x, y] = at(Math.floor(s / per), s % per, a);
      d.strokeStyle = `rgba(255,90,60,${(1 - age[i] / FLASH_TICKS).toFixed(3)})`;
      d.lineWidth = 2; d.strokeRect(x - 0.5, y - 0.5, cw, H.cellH);
    }
    // each learning robot's executed entry (its state, its action)
    const first = tb.side === 0 ? 0 : G.nWest, last = tb.side === 0 ? G.nWest : G.N;
    for (let k = first; k < last; k++) {
      const a0 = G.aux[(t * G.N + k) * 2], s = G.aux[(t * G.N + k) * 2 + 1];
      if (!(a0 >= 0 && a0 < A && s >= 0 && s < tb.S)) continue;
      const [x, y] = at(Math.floor(s / per), s % per, a0);
      d.fillStyle = S.labels.action_colours[a0]; d.strokeStyle = "#000"; d.lineWidth = 1;
      d.beginPath(); d.arc(x + cw / 2, y + H.cellH / 2, Math.min(cw, H.cellH) * 0.32, 0, 2 * Math.PI);
      d.fill(); d.stroke();
    }
    d.fillStyle = "#9aa8a0"; d.font = "9px system-ui, sans-serif"; d.textAlign = "center";
    const short = ["A", "S", "D", "Pc", "Pf"];
    for (let c = 0; c < cols; c++) for (let a = 0; a < A; a++)
      d.fillText(short[a] || String(a), c * (H.pw + 6) + (a + 0.5) * cw, H.h - 11);
  }

  // ---------------------------------------------------------------- DOM ------------
  function clock(s) {
    const m = Math.floor(s / 60), r = s - 60 * m;
    return `${m}:${r.toFixed(1).padStart(4, "0")}`;
  }

  function updateDom() {
    const G = S.G, t = S.cur, b = document.body;
    b.dataset.tick = String(t); $("field").dataset.tick = String(t);
    b.dataset.playing = S.playing ? "1" : "0";
    b.dataset.speed = String(S.speed);
    b.dataset.avail = G ? String(G.avail) : "0";
    b.dataset.overlays = Object.keys(S.overlays).filter((k) => S.overlays[k]).join(",");
    const icon = S.playing ? "pause" : "play";
    if ($("btn-play").dataset.icon !== icon) {
      $("btn-play").dataset.icon = icon;
      $("btn-play").innerHTML = icon === "pause"
        ? '<svg viewBox="0 0 16 16" width="16" height="16" aria-hidden="true"><rect x="3" y="2" width="3.5" height="12" fill="currentColor"/><rect x="9.5" y="2" width="3.5" height="12" fill="currentColor"/></svg>'
        : '<svg viewBox="0 0 16 16" width="16" height="16" aria-hidden="true"><path d="M4 2v12l10-6z" fill="currentColor"/></svg>';
    }
    $("speed").value = String(S.speed);
    if (!G) return;
    $("tick").textContent = String(t); $("ticks").textContent = String(G.T - 1);
    $("clock").textContent = clock(t * G.dt);
    if (G.avail > 0) $("score").textContent = `${G.score[t * 2]} - ${G.score[t * 2 + 1]}`;
    const scrub = $("scrub");
    if (document.activeElement !== scrub || S.playing) scrub.value = String(t);
    updateRobots(t);
  }

  function updateRobots(t) {
    const G = S.G, body = $("robots").tBodies[0];
    const rows = [];
    for (let k = 0; k < G.N; k++) {
      const tag = G.avail ? robotTag(k, t, true) : null;
      if (tag) rows.push([k, tag]);
    }
    $("robots-panel").hidden = rows.length === 0;
    const key = t + ":" + rows.length;
    if (key === S.robotsKey) return;
    S.robotsKey = key;
    body.textContent = "";
    for (const [k, tag] of rows) {
      const tr = document.createElement("tr");
      const side = k < G.nWest ? "West" : "East";
      const cells = [String(G.players[k] ?? k), side, tag[1], tag[2] || ""];
      cells.forEach((text, j) => {
        const td = document.createElement("td");
        if (j === 2) {
          const chip = document.createElement("span");
          chip.className = "tag"; chip.style.background = tag[0]; td.appendChild(chip);
        }
        td.appendChild(document.createTextNode(text));
        tr.appendChild(td);
      });
      body.appendChild(tr);
    }
  }

  function drawGoalMarks() {
    const G = S.G, box = $("goalmarks");
    box.textContent = "";
    if (!G) return;
    for (const [tick, side] of G.goals) {
      const m = document.createElement("span");
      m.className = side; m.title = `${side} goal at ${clock(tick * G.dt)}`;
      m.style.left = (100 * tick / Math.max(1, G.T - 1)).toFixed(3) + "%";
      m.addEventListener("click", () => { pauseForBrowse(); setCur(tick); });
      box.appendChild(m);
    }
    S.goalCount = G.goals.length;
  }

  function setStatus(text) { $("status").textContent = text; }

  // ---------------------------------------------------------------- control --------
  function setCur(t) {
    const G = S.G;
    if (!G || G.avail === 0) return;
    S.cur = Math.min(Math.max(0, Math.round(t)), G.avail - 1);
    document.body.dataset.tick = String(S.cur); // at once (the canvas follows next frame)
    S.dirty = true;
  }

  // control messages go one at a time, in order (concurrent requests could be reordered)
  let postChain = Promise.resolve();
  function post(msg) {
    postChain = postChain.then(() => fetch("/api/control", { method: "POST",
      headers: { "Content-Type": "application/json" }, body: JSON.stringify(msg) }))
      .then((r) => r.json()).then((st) => { applyLiveState(st); return st; })
      .catch(() => setStatus("control request failed"));
    return postChain;
  }

  function pauseForBrowse() {
    S.follow = false;
    if (S.mode === "live") { if (S.playing) post({ cmd: "pause" }); S.playing = false; }
    else S.playing = false;
  }

  function togglePlay() {
    if (!S.G) return;
    if (S.mode === "live") {
      if (!S.playing) S.follow = true;
      post({ cmd: S.playing ? "pause" : "play" });
      S.playing = !S.playing;
    } else {
      if (!S.playing && S.cur >= S.G.T - 1) setCur(0);
      S.playing = !S.playing;
    }
    S.dirty = true;
  }

  function step(n) {
    const G = S.G;
    if (!G) return;
    if (n < 0) { pauseForBrowse(); setCur(S.cur + n); return; }
    if (S.mode === "live") {
      const target = S.cur + n;
      if (target <= G.avail - 1) { pauseForBrowse(); setCur(target); return; }
      const missing = target - (G.avail - 1);
      S.follow = true; S.playing = false;
      setCur(G.avail - 1);
      post({ cmd: "step", value: missing });
    } else { S.playing = false; setCur(S.cur + n); }
  }

  function jumpGoal(dir) {
    const G = S.G;
    if (!G || !G.goals.length) return;
    const ticks = G.goals.map((g) => g[0]).filter((x) => x < G.avail);
    const next = dir > 0 ? ticks.find((x) => x > S.cur) : [...ticks].reverse().find((x) => x < S.cur);
    if (next === undefined) return;
    pauseForBrowse(); setCur(next);
  }

  function setSpeed(v) {
    v = SPEEDS.reduce((a, b) => (Math.abs(Math.log2(b) - Math.log2(v)) < Math.abs(Math.log2(a) - Math.log2(v)) ? b : a));
    S.speed = v;
    if (S.mode === "live") post({ cmd: "speed", value: v });
    S.dirty = true;
  }
  const faster = (dir) => setSpeed(SPEEDS[Math.min(SPEEDS.length - 1, Math.max(0, SPEEDS.indexOf(S.speed) + dir))]);

  function restart() {
    if (S.mode === "live") { S.follow = true; post({ cmd: "restart" }); }
    else { setCur(0); S.playing = true; S.follow = true; }
  }

  function toggleOverlay(name, value) {
    S.overlays[name] = value === undefined ? !S.overlays[name] : !!value;
    const box = document.querySelector(`[data-overlay="${name}"]`);
    if (box) box.checked = S.overlays[name];
    if (name === "heatmap") layoutHeat();
    S.dirty = true;
  }

  function selectGame(dir) {
    if (S.mode !== "view" || S.recordings.length < 2) return;
    const i = (S.recId + dir + S.recordings.length) % S.recordings.length;
    loadRecording(i);
  }

  function onKey(e) {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (e.target && e.target.tagName === "SELECT") return;
    if (!S.G || !S.labels) return;
    const k = e.key;
    let done = true;
    if (k === " " || k === "Spacebar") togglePlay();
    else if (k === "ArrowRight") step(e.shiftKey ? Math.round(1 / S.G.dt) : 1);
    else if (k === "ArrowLeft") step(e.shiftKey ? -Math.round(1 / S.G.dt) : -1);
    else if (k === "g") jumpGoal(1);
    else if (k === "G") jumpGoal(-1);
    else if (k === "Home") { pauseForBrowse(); setCur(0); }
    else if (k === "End") { S.follow = true; setCur(S.G ? S.G.avail - 1 : 0); }
    else if (k === "+" || k === "=") faster(1);
    else if (k === "-" || k === "_") faster(-1);
    else if (k === "r") restart();
    else if (k === "n") selectGame(1);
    else if (k === "p") selectGame(-1);
    else if (k >= "1" && k <= "6") toggleOverlay(S.labels.overlays[+k - 1]);
    else done = false;
    if (done) e.preventDefault();
  }

  // ---------------------------------------------------------------- loop -----------
  function frameLoop(ts) {
    const G = S.G;
    if (G && S.mode === "view" && S.playing) {
      if (S.last !== null) {
        S.acc += (ts - S.last) / 1000 * S.speed / G.dt;
        const n = Math.floor(S.acc);
        if (n > 0) { S.acc -= n; setCur(S.cur + n); }
        if (S.cur >= G.T - 1) { S.playing = false; S.dirty = true; }
      }
      S.last = ts;
    } else { S.last = null; S.acc = 0; }
    if (S.dirty) render();
    requestAnimationFrame(frameLoop);
  }

  // ---------------------------------------------------------------- sources --------
  function showGame(G) {
    S.G = G; S.cur = 0; S.robotsKey = "";
    // the table heatmap is offered only when the game carries the learner's table
    const heat = document.querySelector('[data-overlay="heatmap"]');
    if (heat) heat.closest("label").hidden = !G.table;
    document.body.dataset.table = G.table ? "1" : "0";
    $("west-name").textContent = G.teams[0]; $("east-name").textContent = G.teams[1];
    $("scrub").max = String(G.T - 1);
    layout(); drawGoalMarks();
    document.body.dataset.ready = "1";
    S.dirty = true;
  }

  function loadRecording(i) {
    setStatus("loading " + S.recordings[i].name + " ...");
    S.playing = false;
    return fetch(`/api/recording/${i}`).then((r) => r.json().catch(() => ({})).then((p) => {
      if (!r.ok) throw new Error(p.error || `HTTP ${r.status}`);
      return p;
    })).then((p) => {
      S.recId = i;
      document.body.dataset.game = String(i);
      for (const li of $("games").children) li.classList.toggle("current", +li.dataset.id === i);
      showGame(gameFromRecording(p));
      $("title").textContent = p.name;
      setStatus(`${p.meta.teams[0]} vs ${p.meta.teams[1]}, seed ${p.meta.seed}, ${clock((p.n_ticks - 1) * p.dt)}` +
        (p.table ? ", with table" : "") + (p.commands ? "" : ", no force vectors"));
      S.playing = true;
    }).catch((e) => setStatus(`cannot load recording: ${e.message}`));
  }

  function applyLiveState(st) {
    if (!st || st.error === undefined) return;
    if (S.live && st.version < S.live.version) return; // an answer overtaken by the stream
    S.live = st;
    S.playing = !!st.playing;
    S.speed = st.speed;
    if (st.playing) S.follow = true;
    setStatus((st.over ? "game over" : st.playing ? "live" : "paused") + ` · server tick ${st.tick}` +
      (st.error ? ` · ${st.error}` : ""));
    S.dirty = true;
  }

  function startLive() {
    const es = new EventSource("/api/stream");
    S.es = es;
    es.addEventListener("init", (e) => {
      const init = JSON.parse(e.data);
      showGame(gameFromInit(init));
      document.body.dataset.game = "live";
      S.follow = true;
    });
    es.addEventListener("frames", (e) => {
      const G = S.G;
      if (!G) return;
      for (const fr of JSON.parse(e.data)) addFrame(G, fr);
      if (S.follow) setCur(G.avail - 1);
      if (G.goals.length !== S.goalCount) drawGoalMarks();
      S.dirty = true;
    });
    es.addEventListener("state", (e) => applyLiveState(JSON.parse(e.data)));
    es.onerror = () => setStatus("stream interrupted, reconnecting ...");
  }

  function wire() {
    $("btn-play").addEventListener("click", togglePlay);
    $("btn-step").addEventListener("click", () => step(1));
    $("btn-back").addEventListener("click", () => step(-1));
    $("btn-prev-goal").addEventListener("click", () => jumpGoal(-1));
    $("btn-next-goal").addEventListener("click", () => jumpGoal(1));
    $("btn-restart").addEventListener("click", restart);
    for (const b of document.querySelectorAll("#controls button")) b.addEventListener("click", () => b.blur());
    $("speed").addEventListener("change", (e) => { setSpeed(+e.target.value); e.target.blur(); });
    $("scrub").addEventListener("input", (e) => { pauseForBrowse(); setCur(+e.target.value); });
    $("scrub").addEventListener("change", (e) => e.target.blur());
    for (const box of document.querySelectorAll("[data-overlay]")) {
      S.overlays[box.dataset.overlay] = box.checked;
      box.addEventListener("change", () => { toggleOverlay(box.dataset.overlay, box.checked); box.blur(); });
    }
    window.addEventListener("keydown", onKey);
    window.addEventListener("resize", () => { layout(); });
  }

  /** The colour key of the rings: actions, then MarketTeam's roles. */
  function colourKey(lb) {
    const key = $("colour-key");
    key.textContent = "";
    const add = (names, colours, head) => {
      key.appendChild(document.createTextNode(head));
      names.forEach((name, i) => {
        const chip = document.createElement("span");
        chip.className = "tag"; chip.style.background = colours[i % colours.length];
        key.appendChild(chip);
        key.appendChild(document.createTextNode(name + "  "));
      });
    };
    add(lb.action_short, lb.action_colours, "actions: ");
    key.appendChild(document.createElement("br"));
    add(lb.roles, lb.role_colours, "roles: ");
  }

  function start() {
    wire();
    fetch("/api/session").then((r) => r.json()).then((sess) => {
      S.mode = sess.mode; S.labels = sess.labels;
      colourKey(sess.labels);
      document.body.dataset.mode = sess.mode;
      $("mode-badge").textContent = sess.mode === "live" ? "live" : "recording";
      $("title").textContent = sess.title || "";
      document.title = `antsoccer · ${sess.title || sess.mode}`;
      if (sess.mode === "live") {
        if (sess.state) applyLiveState(sess.state);
        startLive();
      } else {
        S.recordings = sess.recordings;
        const list = $("games");
        sess.recordings.forEach((r, i) => {
          const li = document.createElement("li");
          li.dataset.id = String(i);
          li.appendChild(document.createTextNode(r.name + " "));
          const sm = document.createElement("small");
          sm.textContent = `${r.teams[0]} ${r.score[0]}-${r.score[1]} ${r.teams[1]} · ${r.length_s}s` +
            (r.table ? " · table" : "");
          li.appendChild(sm);
          li.addEventListener("click", () => loadRecording(i));
          list.appendChild(li);
        });
        $("games-panel").hidden = sess.recordings.length < 2;
        if (sess.recordings.length) loadRecording(0);
      }
      requestAnimationFrame(frameLoop);
    }).catch((e) => setStatus(`cannot reach the viewer server: ${e.message}`));
  }

  // read-only view of the state, for tests and the curious
  window.antsoccerViewer = {
    state: () => ({ mode: S.mode, tick: S.cur, avail: S.G ? S.G.avail : 0, playing: S.playing,
      speed: S.speed, follow: S.follow, goals: S.G ? S.G.goals.map((g) => g.slice()) : [],
      overlays: Object.assign({}, S.overlays), recording: S.recId,
      labels: (S.labelBoxes || []).slice(), robots: S.G ? S.G.N : 0 }),
  };
  start();
})();
