"""Environment throughput: ``python -m antsoccer.envs.bench [--games 64] [--seconds 3] [--json]``.

Measures env steps and agent-steps per wall second, on one core (the kernels are
single-threaded), for the PettingZoo ParallelEnv (one game, Python dicts per step) and the
vector env (a compiled batch of games), each with macro actions (a step = one decision
interval, 20 ticks) and raw control (a step = one tick).  Actions are uniformly random,
drawn before timing.  Also reports simulated ticks per second, since a macro step runs
20 ticks of physics and of both teams' code.  ``--vmas`` adds VMAS's football scenario
(5 agents a side against its scripted AI, one physics step per env step; ``pip install
vmas``, which brings torch) measured in the same process.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time

import numpy as np

CASES = (
    ("macro", {"control": "macro"}),
    ("raw", {"control": "raw", "observation": "vector", "reward": "goals"}),
)


def _time_loop(step, reset, budget_s: float) -> tuple[int, float]:
    reset()
    step()  # warm (compiled already by reset's first call)
    n = 0
    t0 = time.perf_counter()
    while True:
        for _ in range(50):
            if step():
                reset()
            n += 1
        dt = time.perf_counter() - t0
        if dt >= budget_s:
            return n, dt


def bench_parallel(opponent: str = "brian", seconds: float = 3.0, **options) -> dict:
    """Steps per second of the PettingZoo ParallelEnv (one game)."""
    from antsoccer.envs import soccer_parallel_env

    env = soccer_parallel_env(opponent=opponent, **options)
    rng = np.random.default_rng(0)
    agents = env.possible_agents
    pool = [{a: env.action_space(a).sample() for a in agents} for _ in range(256)]
    for space in (env.action_space(a) for a in agents):
        space.seed(int(rng.integers(1 << 30)))
    state = {"i": 0}

    def step():
        state["i"] += 1
        _, _, _, trunc, _ = env.step(pool[state["i"] % len(pool)])
        return any(trunc.values())

    steps, dt = _time_loop(step, lambda: env.reset(seed=int(rng.integers(1 << 30))), seconds)
    ticks = env.batch.config.ticks_per_decision
    return {"env": "ParallelEnv", "games": 1, "control": env.config.control,
            "ticks_per_step": ticks, "env_steps_per_s": steps / dt,
            "agent_steps_per_s": steps * len(agents) / dt,
            "ticks_per_s": steps * ticks / dt}


def bench_vector(n_games: int = 64, opponent: str = "brian", seconds: float = 3.0,
                 **options) -> dict:
    """Steps per second of the vector env (a compiled batch of n_games games)."""
    import gymnasium as gym

    import antsoccer.envs  # noqa: F401  (registers the ids)

    envs = gym.make_vec("antsoccer/Soccer5v5-v0", num_envs=n_games, opponent=opponent,
                        **options)
    envs.action_space.seed(0)
    pool = [envs.action_space.sample() for _ in range(64)]
    state = {"i": 0}

    def step():
        state["i"] += 1
        envs.step(pool[state["i"] % len(pool)])
        return False  # next-step autoreset: never reset by hand

    steps, dt = _time_loop(step, lambda: envs.reset(seed=0), seconds)
    u = envs.unwrapped
    ticks = u.config.ticks_per_decision
    nf = u.config.n_agents
    return {"env": "VectorEnv", "games": n_games, "control": u.config.control,
            "ticks_per_step": ticks, "env_steps_per_s": steps / dt,
            "agent_steps_per_s": steps * n_games * nf / dt,
            "ticks_per_s": steps * n_games * ticks / dt}


def bench_vmas(n_games: int = 64, seconds: float = 3.0, n_agents: int = 5) -> dict:
    """VMAS's football scenario beside ours (``pip install vmas``; torch on one thread):
    n_agents learning agents a side against its scripted AI, random continuous actions."""
    import torch
    import vmas

    torch.set_num_threads(1)
    env = vmas.make_env("football", num_envs=n_games, device="cpu", continuous_actions=True,
                        seed=0, n_blue_agents=n_agents, n_red_agents=n_agents,
                        ai_red_agents=True)
    pool = [[env.get_random_action(a) for a in env.agents] for _ in range(16)]
    state = {"i": 0}

    def step():
        state["i"] += 1
        _, _, dones, _ = env.step(pool[state["i"] % len(pool)])
        if bool(dones.any()):
            for g in torch.nonzero(dones).flatten().tolist():
                env.reset_at(g)
        return False

    steps, dt = _time_loop(step, env.reset, seconds)
    return {"env": f"VMAS football {vmas.__version__}", "games": n_games, "control": "raw",
            "ticks_per_step": 1, "env_steps_per_s": steps / dt,
            "agent_steps_per_s": steps * n_games * n_agents / dt,
            "ticks_per_s": steps * n_games / dt}


def bench_envs(n_games: int = 64, opponent: str = "brian", seconds: float = 3.0) -> list[dict]:
    """All cases: ParallelEnv and VectorEnv, macro and raw control."""
    rows = []
    for _, options in CASES:
        rows.append(bench_parallel(opponent, seconds, **options))
        rows.append(bench_vector(n_games, opponent, seconds, **options))
    return rows


def format_rows(rows: list[dict]) -> str:
    head = ("| env | games | control | ticks/step | env steps/s | agent-steps/s | ticks/s |\n"
            "|---|---|---|---|---|---|---|")
    lines = [head]
    for r in rows:
        lines.append(f"| {r['env']} | {r['games']} | {r['control']} | {r['ticks_per_step']} | "
                     f"{r['env_steps_per_s']:,.0f} | {r['agent_steps_per_s']:,.0f} | "
                     f"{r['ticks_per_s']:,.0f} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m antsoccer.envs.bench", description=__doc__.split(
        "\n")[0])
    p.add_argument("--games", type=int, default=64, help="games of the vector env (64)")
    p.add_argument("--opponent", default="brian", help="opponent team (brian)")
    p.add_argument("--seconds", type=float, default=3.0, help="timing budget per case (3)")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.add_argument("--vmas", action="store_true",
                   help="also measure VMAS's football scenario (pip install vmas)")
    a = p.parse_args(argv)
    rows = bench_envs(a.games, a.opponent, a.seconds)
    if a.vmas:
        rows.append(bench_vmas(a.games, a.seconds))
    machine = {"cpu_count": os.cpu_count(), "python": platform.python_version(),
               "platform": platform.platform()}
    if a.json:
        print(json.dumps({"cases": rows, "machine": machine, "opponent": a.opponent}, indent=2))
    else:
        print(f"opponent {a.opponent}; one core; {machine['platform']}")
        print(format_rows(rows))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
