"""Figures of a run: the paper's Figure 5 (with the statistics it could not afford) and
the formation picture.  matplotlib with the Agg backend; PNG and SVG."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from antsoccer.experiments.analysis import (
    ACTIONS,
    ATTACK,
    DEFEND,
    SUPPORT,
    block_means,
    bootstrap_means,
    by_unit_stage,
    column,
    diamond_ticks,
)
from antsoccer.fileio import writing

ACTION_COLOURS = ("#d62728", "#2ca02c", "#1f77b4", "#9467bd", "#ff7f0e")
#: the ball: black with a white rim, unlike every action colour
BALL = {"color": "black", "mec": "white", "mew": 1.2}


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def trend_line(games: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray, float]:
    """The straight line the report tests: least squares through the seeds' per-game
    score-rates (the mean of the seeds' own lines).  games: one float[n] per seed.
    Returns (x: game numbers from 1, y: the line, slope per game)."""
    n = min(len(g) for g in games)
    mean = np.mean([g[:n] for g in games], axis=0)
    x = np.arange(1, n + 1, dtype=np.float64)
    if n < 2:
        return x, mean, float("nan")
    b, a = np.polyfit(x, mean, 1)
    return x, a + b * x, float(b)


def _seeds(n: int) -> str:
    return f"{n} seed" if n == 1 else f"{n} seeds"


def figure5(rows: list[dict], stages, out_dir: Path, every: int = 10) -> list[Path]:
    """Figure 5 (see :func:`figure5_figure`) as figure5.png and figure5.svg in out_dir."""
    plt = _pyplot()
    fig = figure5_figure(rows, stages, every)
    paths = [out_dir / "figure5.png", out_dir / "figure5.svg"]
    for p in paths:
        with writing(p):
            fig.savefig(p, dpi=120)
    plt.close(fig)
    return paths


def figure5_figure(rows: list[dict], stages, every: int = 10):
    """One panel per stage, each with its own y range: every seed's 10-game score-rate
    means (light dots), the seeds' mean (dark dots) with its 95% bootstrap band across
    seeds, and the least-squares line whose slope the report tests (red)."""
    plt = _pyplot()
    groups = by_unit_stage(rows)
    n = len(stages)
    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.9), squeeze=False)
    letters = "abcdefghijklmnop"
    n_seeds = 0
    keys: dict = {}
    for s, (opponent, _games) in enumerate(stages):
        ax = axes[0, s]
        games = [column(g, "score_rate") for (seed, st), g in sorted(groups.items()) if st == s]
        games = [g for g in games if len(g)]
        n_seeds = max(n_seeds, len(games))
        every_s = every if games and min(len(g) for g in games) >= every else 1
        curves = [block_means(g, every_s) for g in games]
        curves = [c for c in curves if len(c)]
        if curves:
            m = min(len(c) for c in curves)
            arr = np.array([c[:m] for c in curves])
            x = np.arange(m) * every_s + (every_s + 1) / 2  # each block's centre game
            for c in arr:
                ax.plot(x, c, ".", color="#9ecae1", ms=3.5, zorder=1)
            mean = arr.mean(axis=0)
            if len(arr) > 1:
                band = np.array([np.percentile(bootstrap_means(col, 2000), [2.5, 97.5])
                                 for col in arr.T])
                ax.fill_between(x, band[:, 0], band[:, 1], color="#c6dbef", alpha=0.6,
                                zorder=0)
            ax.plot(x, mean, "o", color="#08519c", ms=4, zorder=3)
            lx, ly, b = trend_line(games)
            ax.plot(lx, ly, "-", color="#d62728", lw=2, zorder=4, label="least-squares line")
            ax.text(0.02, 0.97, f"slope {b * 100:+.2f} per 100 games", transform=ax.transAxes,
                    va="top", fontsize=7.5, color="#d62728",
                    bbox={"facecolor": "white", "alpha": 0.8, "edgecolor": "none"})
            keys = {f"each seed ({every_s}-game means)": ("." , "#9ecae1"),
                    "mean of seeds": ("o", "#08519c")}
        ax.axhline(0, color="#888", lw=0.8)
        ax.set_title(f"({letters[s]}) {opponent}")
        ax.set_xlabel("game of the stage")
        ax.set_ylabel("score-rate (Eq. 1)" if s == 0 else "score-rate")
    if n_seeds:
        from matplotlib.lines import Line2D
        from matplotlib.patches import Patch

        handles = [Line2D([], [], ls="", marker=mk, color=c, label=lab)
                   for lab, (mk, c) in keys.items()]
        handles.insert(1, Patch(color="#c6dbef", label="95% bootstrap band of the mean"))
        handles.append(Line2D([], [], color="#d62728", lw=2,
                              label="least-squares line (the slope the report tests)"))
        fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8,
                   frameon=False)
    fig.suptitle(f"Score-rate through the curriculum ({_seeds(n_seeds)}; each panel its own "
                 "y scale)")
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    return fig


#: the shape the diamond share counts, for a stage where no tick is a diamond (m, own frame)
DIAMOND_TEMPLATE = {ATTACK: (0.0, 0.0), "left": (-0.3, 0.35), "right": (-0.3, -0.35),
                    DEFEND: (-0.7, 0.0)}


def diamond_mean(samples_list) -> dict | None:
    """Mean (dx, dy) of the attacker, the left (dy > 0) and right supporter and the defender
    over the ticks that count as a diamond; None when there are none."""
    pos: dict = {ATTACK: [], "left": [], "right": [], DEFEND: []}
    for f in samples_list:
        if f.shape[1] != 4:
            continue
        for t in np.flatnonzero(diamond_ticks(f)):
            a = f[t, :, 0].astype(int)
            for k in range(4):
                key = a[k] if a[k] != SUPPORT else ("left" if f[t, k, 2] > 0 else "right")
                pos[key].append(f[t, k, 1:3])
    if not pos[ATTACK]:
        return None
    return {k: np.mean(v, axis=0) for k, v in pos.items()}


def _draw_diamond(ax, corners: dict, observed: bool) -> None:
    order = [ATTACK, "left", DEFEND, "right", ATTACK]
    xy = np.array([corners[k] for k in order])
    ax.plot(xy[:, 0], xy[:, 1], "-" if observed else "--", color="k", lw=1.2,
            alpha=0.9 if observed else 0.5, zorder=5)
    colours = {ATTACK: ACTION_COLOURS[ATTACK], "left": ACTION_COLOURS[SUPPORT],
               "right": ACTION_COLOURS[SUPPORT], DEFEND: ACTION_COLOURS[DEFEND]}
    for key, (x, y) in corners.items():  # the corners, in their action's colour
        ax.plot(x, y, "D", ms=5, color=colours[key], mec="k", alpha=0.9 if observed else 0.5,
                zorder=6)


def formation_figure(formations, stages, out_path: Path) -> Path | None:
    """The formation picture (see :func:`formation_plot`) as a PNG; None without data."""
    if not formations:
        return None
    plt = _pyplot()
    fig = formation_plot(formations, stages)
    with writing(out_path):
        fig.savefig(out_path, dpi=110)
    plt.close(fig)
    return out_path


def formation_plot(formations, stages):
    """Where the field players stand relative to the ball, by action, in the last recorded
    game(s) of each stage: the team attacks to the right; the ball is at (0, 0); big dots
    are each action's mean (dx, dy); the black outline is the mean diamond (the ticks the
    report counts as one), dashed where no tick was one (then the shape it looks for)."""
    plt = _pyplot()
    n = len(stages)
    fig, axes = plt.subplots(1, n, figsize=(4.0 * n, 4.2), sharex=True, sharey=True,
                             squeeze=False)
    handles = {}
    for s, (opponent, _) in enumerate(stages):
        ax = axes[0, s]
        data = [f for seed, st, g, f in formations if st == s]
        share = float("nan")
        if data:
            allf = np.concatenate(data, axis=0).reshape(-1, 3)
            step = max(1, len(allf) // 4000)
            for i, name in enumerate(ACTIONS):
                sel = allf[::step][allf[::step, 0] == i]
                if len(sel):
                    ax.plot(sel[:, 1], sel[:, 2], ".", ms=1.5, alpha=0.35,
                            color=ACTION_COLOURS[i])
                    full = allf[allf[:, 0] == i]
                    (h,) = ax.plot(full[:, 1].mean(), full[:, 2].mean(), "o", ms=9,
                                   color=ACTION_COLOURS[i], mec="k", zorder=6)
                    handles[name] = h
            dm = diamond_mean(data)
            ticks = sum(int(diamond_ticks(f).sum()) for f in data if f.shape[1] == 4)
            total = sum(len(f) for f in data)
            share = ticks / total if total else float("nan")
            _draw_diamond(ax, dm if dm is not None else DIAMOND_TEMPLATE, dm is not None)
            note = (f"diamond share {share:.4f} ({ticks} of {total} ticks)" if dm is not None
                    else "no diamond tick (dashed: the shape counted)")
            ax.text(0.02, 0.98, note, transform=ax.transAxes, va="top", fontsize=7)
        (hb,) = ax.plot(0, 0, "o", ms=8, zorder=7, **BALL)
        handles["ball (origin)"] = hb
        ax.set_xlim(-1.2, 1.2)
        ax.set_ylim(-0.9, 0.9)
        ax.set_aspect("equal")
        ax.set_title(f"{opponent}")
        ax.set_xlabel("dx from ball (m; attacking +x)")
        if s == 0:
            ax.set_ylabel("dy from ball (m; + is left)")
    from matplotlib.lines import Line2D

    handles["mean diamond (its ticks)"] = Line2D([], [], color="k", lw=1.2, marker="D", ms=4)
    handles["the shape counted"] = Line2D([], [], color="k", lw=1.2, ls="--", alpha=0.5)
    fig.legend(list(handles.values()), list(handles), loc="lower center",
               ncol=len(handles), fontsize=8, frameon=False)
    fig.suptitle("Field players relative to the ball by action, last game of each stage "
                 "(big dots: mean dx, dy)")
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    return fig
