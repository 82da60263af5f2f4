"""Write ``docs/envs.md`` from the env classes' docstrings: ``python -m antsoccer.envs.docs``.

The env cards live in the docstrings (Gymnasium's fixed sections); this module only
assembles them, with the registered ids and the options of
:class:`~antsoccer.envs.batch.EnvConfig` (read from its ``#:`` comments), so the page
can never drift from the code (``tests/test_envs.py`` checks that it is up to date).
"""

from __future__ import annotations

import argparse
import inspect
import re
import textwrap
from dataclasses import MISSING, fields
from pathlib import Path

from antsoccer.envs import ENV_IDS
from antsoccer.envs.batch import EnvConfig

HEADER = """# Environments

Gymnasium and PettingZoo environments of the SoccerBots world and the paper's learning
team (install with `pip install "antsoccer[envs]"`).  This page is generated from the env
classes' docstrings by `python -m antsoccer.envs.docs`; edit those, not this page.

```python
import gymnasium as gym
import antsoccer.envs  # registers the antsoccer/ ids

env = gym.make("antsoccer/Soccer5v5-v0", opponent="brian")      # one agent, whole side
envs = gym.make_vec("antsoccer/Soccer5v5-v0", num_envs=64)      # compiled batch of games
par = antsoccer.envs.soccer_parallel_env(opponent="brian")      # PettingZoo: 4 agents
```

`gym.make("antsoccer.envs:antsoccer/Soccer5v5-v0")` works without the import (Gymnasium
imports the module first).  Gymnasium 1.x loads no plugin entry points, so the ids are
registered by `import antsoccer.envs`, not by an entry point.

Every variant passes Gymnasium's `check_env` and PettingZoo's `parallel_api_test` and
`parallel_seed_test`; driven by the learning team's table, the env plays the built-in
team's games bit for bit.  A deep-RL baseline beside the tabular team (Stable-Baselines3
PPO, extra `rl`): [baseline.md](baseline.md).
"""


def config_options() -> list[tuple[str, str, str]]:
    """(name, default, doc) of every EnvConfig field, docs from the source's ``#:`` comments."""
    src = inspect.getsource(EnvConfig).splitlines()
    docs: dict[str, str] = {}
    current = None
    for line in src:
        m = re.match(r"\s+(\w+): [^=]+=.*?#:\s*(.*)$", line)
        if m:
            current = m.group(1)
            docs[current] = m.group(2).strip()
            continue
        m = re.match(r"\s+#:\s*(.*)$", line)
        if m and current:
            docs[current] += " " + m.group(1).strip()
            continue
        current = None
    out = []
    for f in fields(EnvConfig):
        if f.default is not MISSING:
            default = repr(f.default)
        else:
            default = f"{f.default_factory.__name__}()"
        out.append((f.name, default, docs.get(f.name, "")))
    return out


def _card(cls) -> str:
    doc = inspect.cleandoc(cls.__doc__ or "")
    doc = re.sub(r"^## ", "### ", doc, flags=re.M)
    doc = re.sub(r":(?:class|func|meth|mod|data|attr):`~?([\w.]+)`", r"`\1`", doc)
    doc = doc.replace("``", "`")
    return doc


def ladder_section() -> str:
    """The opponents from the weakest to the strongest, from the ladders shipped in
    ``antsoccer/data/ladder.json`` (``antsoccer ladder``, docs/ladder.md)."""
    from antsoccer.experiments.ladder import published

    ladders = {lad["length_s"]: lad for lad in published()}
    lengths = sorted(ladders)
    main = 120.0 if 120.0 in ladders else lengths[0]  # the envs' default game length
    by_len = {n: {r["team"]: r for r in ladders[n]["ratings"]} for n in lengths}
    lines = ["## Opponents: the ladder, bottom up\n",
             "Every built-in team is an `opponent` (registry names, any case: `dooghomog`, "
             "`DoogHomoG`).  Ranked by `antsoccer ladder` (a seeded round robin on both "
             "sides, Bradley-Terry ratings on wins, draws and losses, Elo scale, mean 0; "
             "docs/ladder.md), weakest first, so that a learner can climb it from the "
             "bottom up:\n",
             "```python",
             "from antsoccer.experiments.ladder import ladder_order",
             "",
             f"for opponent in ladder_order({main:g}):  # weakest first",
             "    env = gym.make(\"antsoccer/Soccer5v5-v0\", opponent=opponent)",
             "    ...  # train until it wins, then go on up",
             "```\n",
             "| step | opponent | " + " | ".join(f"rating at {n:g} s [95%]" for n in lengths)
             + " |",
             "|---|---|" + "---|" * len(lengths)]
    order = [r["team"] for r in ladders[main]["ratings"]][::-1]
    for k, team in enumerate(order, 1):
        cells = []
        for n in lengths:
            r = by_len[n].get(team)
            cells.append("-" if r is None else
                         f"{r['rating']:+.0f} [{r['low']:+.0f}, {r['high']:+.0f}] "
                         f"(rank {r['rank']})")
        lines.append(f"| {k} | `{team}` | " + " | ".join(cells) + " |")
    cmds = "; ".join(f"`{ladders[n]['command']}`" for n in lengths)
    lines.append(f"\n`braitenberg` is the learning team with its packaged trained table "
                 f"(`braitenberg-fresh`, a fresh one, is not in the ladder).  Made by {cmds}, "
                 "then `python -m antsoccer.experiments.ladder --publish RUN_DIR...`; a "
                 "team's neighbours within its interval are as strong as it.\n")
    return "\n".join(lines)


def render() -> str:
    from antsoccer.envs.gym_env import SoccerEnv, SoccerVectorEnv
    from antsoccer.envs.soccer_v0 import SoccerParallelEnv

    parts = [HEADER, "## Registered ids\n",
             "| id | defaults | what |", "|---|---|---|"]
    for env_id, (kwargs, what) in ENV_IDS.items():
        kw = ", ".join(f"{k}={v!r}" for k, v in kwargs.items()) or "(the defaults below)"
        parts.append(f"| `{env_id}` | {kw} | {what} |")
    parts.append("\nEach id makes a `SoccerEnv` with `gym.make` and a `SoccerVectorEnv` with "
                 "`gym.make_vec`; the PettingZoo env is `antsoccer.envs.soccer_parallel_env` "
                 "(module `antsoccer.envs.soccer_v0`, `parallel_env()` and `env()`).\n")
    parts.append("## Options (every env)\n")
    parts.append("| option | default | meaning |")
    parts.append("|---|---|---|")
    for name, default, doc in config_options():
        parts.append(f"| `{name}` | `{default}` | {doc} |")
    parts.append("")
    for title, cls in (("SoccerParallelEnv (PettingZoo)", SoccerParallelEnv),
                       ("SoccerEnv (Gymnasium)", SoccerEnv),
                       ("SoccerVectorEnv (Gymnasium vector)", SoccerVectorEnv)):
        parts.append(f"## {title}\n")
        parts.append(_card(cls))
        parts.append("")
    parts.append(ladder_section())
    parts.append(textwrap.dedent("""\
        ## Speed

        `python -m antsoccer.envs.bench` (see `docs/baseline.md` for the figures measured
        here).

        ## Determinism

        A game is a function of its seed and the actions: `reset(seed=s)` plays game seed
        `s` (the vector env: `s, s + 1, ...`), and the same actions give the same game bit
        for bit.  With `decision="learner"` and the learning team's decisions
        (`antsoccer.envs.tabular.TabularAgent`), the env replays the built-in learning
        team's games exactly, learning included (same goals, same final table).
        """))
    return "\n".join(parts).rstrip() + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m antsoccer.envs.docs")
    p.add_argument("--out", default="docs/envs.md", help="file to write (docs/envs.md); "
                   "- prints it")
    a = p.parse_args(argv)
    text = render()
    if a.out == "-":
        print(text, end="")
    else:
        Path(a.out).parent.mkdir(parents=True, exist_ok=True)
        Path(a.out).write_text(text)
        print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
