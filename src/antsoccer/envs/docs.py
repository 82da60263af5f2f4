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
