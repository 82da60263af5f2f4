"""Figures of a run: the paper's Figure 5 (with the statistics it could not afford) and
the formation picture.  matplotlib with the Agg backend; PNG and SVG."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from antsoccer.experiments.analysis import ACTIONS, block_means, by_unit_stage, column, t975

ACTION_COLOURS = ("#d62728", "#2ca02c", "#1f77b4", "#9467bd", "#ff7f0e")


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def trend(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """The 'general tendency' curve: a quadratic least-squares fit (a line below 4 points)."""
    if len(x) < 2:
        return y
    deg = 2 if len(x) >= 4 else 1
    return np.polyval(np.polyfit(x, y, deg), x)


def figure5(rows: list[dict], stages, out_dir: Path, every: int = 10) -> list[Path]:
    """One panel per stage: 10-game score-rate means (dots per seed, the seeds' mean in
    blue with a 95% band across seeds) and the trend of the mean (red)."""
    plt = _pyplot()
    groups = by_unit_stage(rows)
    n = len(stages)
    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.6), sharey=True, squeeze=False)
    letters = "abcdefghijklmnop"
    for s, (opponent, _games) in enumerate(stages):
        ax = axes[0, s]
        curves = [block_means(column(g, "score_rate"), every)
                  for (seed, st), g in sorted(groups.items()) if st == s]
        curves = [c for c in curves if len(c)]
        if curves:
            m = min(len(c) for c in curves)
            arr = np.array([c[:m] for c in curves])
            x = (np.arange(m) + 1) * every
            for c in arr:
                ax.plot(x, c, ".", color="#9ecae1", ms=3, zorder=1)
            mean = arr.mean(axis=0)
            if len(arr) > 1:
                half = t975(len(arr) - 1) * arr.std(axis=0, ddof=1) / np.sqrt(len(arr))
                ax.fill_between(x, mean - half, mean + half, color="#c6dbef", alpha=0.6,
                                zorder=0, label="95% band (seeds)")
            ax.plot(x, mean, "o", color="#08519c", ms=3.5, zorder=3, label="mean of seeds")
            ax.plot(x, trend(x.astype(float), mean), "-", color="#d62728", lw=2, zorder=4,
                    label="trend")
        ax.axhline(0, color="#888", lw=0.8)
        ax.set_title(f"({letters[s]}) {opponent}")
        ax.set_xlabel(f"game (mean of every {every})")
        if s == 0:
            ax.set_ylabel("score-rate")
            if curves:
                ax.legend(loc="best", fontsize=7)
    fig.suptitle(f"Score-rate through the curriculum ({len(curves) if stages else 0} seeds)")
    fig.tight_layout()
    paths = [out_dir / "figure5.png", out_dir / "figure5.svg"]
    for p in paths:
        fig.savefig(p, dpi=120)
    plt.close(fig)
    return paths


def formation_figure(formations, stages, out_path: Path) -> Path | None:
    """Where the field players stand relative to the ball, by action, in the last recorded
    game(s) of each stage: the team attacks to the right; the ball is at (0, 0)."""
    if not formations:
        return None
    plt = _pyplot()
    n = len(stages)
    fig, axes = plt.subplots(1, n, figsize=(4.0 * n, 3.4), sharex=True, sharey=True,
                             squeeze=False)
    for s, (opponent, _) in enumerate(stages):
        ax = axes[0, s]
        data = [f for seed, st, g, f in formations if st == s]
        if data:
            allf = np.concatenate(data, axis=0).reshape(-1, 3)
            step = max(1, len(allf) // 4000)
            for i, name in enumerate(ACTIONS):
                sel = allf[::step][allf[::step, 0] == i]
                if len(sel):
                    ax.plot(sel[:, 1], sel[:, 2], ".", ms=1.5, alpha=0.35,
                            color=ACTION_COLOURS[i])
                    full = allf[allf[:, 0] == i]
                    ax.plot(full[:, 1].mean(), np.abs(full[:, 2]).mean(), "o", ms=9,
                            color=ACTION_COLOURS[i], mec="k", label=name)
        ax.plot(0, 0, "o", color="orange", mec="k", ms=7)
        ax.set_xlim(-1.2, 1.2)
        ax.set_ylim(-0.9, 0.9)
        ax.set_aspect("equal")
        ax.set_title(f"{opponent}")
        ax.set_xlabel("dx from ball (m, attacking +x)")
        if s == 0:
            ax.set_ylabel("dy from ball (m)")
            ax.legend(loc="lower left", fontsize=6, markerscale=0.6)
    fig.suptitle("Field players relative to the ball by action (big dots: mean dx, mean |dy|)")
    fig.tight_layout()
    fig.savefig(out_path, dpi=110)
    plt.close(fig)
    return out_path
