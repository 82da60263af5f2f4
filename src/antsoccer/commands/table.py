"""``antsoccer table FILE``: show an experience table as the paper's mapping.

Prints ``ballCell, closest, dominance -> the five action probabilities`` (the greedy action
marked) and, with ``--png``, draws the table as a heatmap: one panel per ballCell laid
out like the field (own goal on the left), each panel 9 rows (closest x dominance) by 5
actions.
"""

from __future__ import annotations

import numpy as np

from antsoccer.commands.common import print_json
from antsoccer.learning.state import CLOSEST_NAMES, DOMINANCE_NAMES, split_index
from antsoccer.learning.table import ACTIONS, ExperienceTable

NAME = "table"
HELP = "print an experience table as ballCell, closest, dominance -> probabilities"

SHORT = ("attack", "support", "defend", "pass-cl", "pass-fw")


def add_arguments(p) -> None:
    p.add_argument("file", help="experience table file (JSON, written by `antsoccer train`)")
    p.add_argument("--png", metavar="OUT", default=None, help="also draw it as a heatmap PNG")
    p.add_argument("--json", action="store_true", help="print the mapping as JSON")


def mapping_rows(table: ExperienceTable) -> list[dict]:
    cfg = table.config
    p = table.probabilities
    rows = []
    for s in range(cfg.n_states):
        cell, cl, dom, rank = split_index(s, cfg.state_ranks)
        rows.append({"state": s, "ballCell": cell, "row": cell // cfg.grid_cols,
                     "col": cell % cfg.grid_cols, "closest": CLOSEST_NAMES[cl],
                     "dominance": DOMINANCE_NAMES[dom],
                     **({"rank": rank} if cfg.state_ranks > 1 else {}),
                     "probabilities": dict(zip(ACTIONS, (float(x) for x in p[s]))),
                     "visited": bool(np.any(table.q[s] != 0.0))})
    return rows


def draw(table: ExperienceTable, out: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cfg = table.config
    R, C = cfg.grid_rows, cfg.grid_cols
    p = table.probabilities
    tall = 1 + (cfg.state_ranks - 1) * 0.8
    fig, axes = plt.subplots(R, C, figsize=(3.3 * C + 1.2, 2.9 * R * tall + 0.9), squeeze=False)
    vmax = max(0.4, float(p.max()))
    ranks = cfg.state_ranks
    per_cell = 9 * ranks
    labels = [f"{CLOSEST_NAMES[c]} / {DOMINANCE_NAMES[d]}" + (f" / r{k}" if ranks > 1 else "")
              for c in range(3) for d in range(3) for k in range(ranks)]
    im = None
    for r in range(R):
        for c in range(C):
            ax = axes[R - 1 - r][c]  # row 0 (y < 0) at the bottom, like the field
            cell = r * C + c
            block = p[cell * per_cell:(cell + 1) * per_cell]
            im = ax.imshow(block, vmin=0.0, vmax=vmax, cmap="viridis", aspect="auto")
            for i in range(per_cell):
                best = int(np.argmax(block[i]))
                for a in range(5):
                    ax.text(a, i, f"{block[i, a]:.2f}", ha="center", va="center", fontsize=6,
                            color="white" if block[i, a] < 0.6 * vmax else "black",
                            fontweight="bold" if a == best else "normal")
            ax.set_title(f"ballCell {cell} (row {r}, col {c})", fontsize=8)
            ax.set_xticks(range(5))
            ax.set_xticklabels(SHORT if r == 0 else [""] * 5, fontsize=7, rotation=30)
            ax.set_yticks(range(per_cell))
            ax.set_yticklabels(labels if c == 0 else [""] * per_cell, fontsize=6)
    fig.suptitle(f"experience table: P(action | ballCell, closest, dominance), GD {cfg.gd}, "
                 f"{table.games_played} games  (own goal on the left, attacking right)",
                 fontsize=10)
    fig.colorbar(im, ax=axes, shrink=0.8, label="probability")
    fig.savefig(out, dpi=110)
    plt.close(fig)


def run(args) -> int:
    from antsoccer.fileio import check_output_file

    if args.png:  # a missing folder or a file of the user's: refused before any output
        check_output_file(args.png, "--png")
    table = ExperienceTable.load(args.file)
    rows = mapping_rows(table)
    if args.json:
        print_json({"file": args.file, "grid": [table.config.grid_rows, table.config.grid_cols],
                    "games_played": table.games_played, "actions": list(ACTIONS),
                    "mapping": rows})
    else:
        cfg = table.config
        print(f"{args.file}: GD {cfg.gd}, {cfg.n_states} states x 5 actions, "
              f"{table.games_played} games played")
        rank_head = f" {'rank':>4}" if cfg.state_ranks > 1 else ""
        print(f"{'ballCell':>8} {'(r,c)':>6} {'closest':>9} {'dominance':>9}{rank_head}  "
              + " ".join(f"{a:>8}" for a in SHORT) + "   best")
        for row in rows:
            probs = list(row["probabilities"].values())
            best = int(np.argmax(probs))
            mark = SHORT[best] if row["visited"] else "-"
            print(f"{row['ballCell']:>8} {'(' + str(row['row']) + ',' + str(row['col']) + ')':>6} "
                  f"{row['closest']:>9} {row['dominance']:>9}"
                  + (f" {row['rank']:>4}" if "rank" in row else "") + "  "
                  + " ".join(f"{x:8.3f}" for x in probs) + f"   {mark}")
    if args.png:
        draw(table, args.png)
        if not args.json:
            print(f"heatmap written to {args.png}")
    return 0
