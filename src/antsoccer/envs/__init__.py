"""Gymnasium and PettingZoo environments of antsoccer (``pip install "antsoccer[envs]"``).

``import antsoccer.envs`` registers the Gymnasium ids of :data:`ENV_IDS`::

    import gymnasium as gym
    import antsoccer.envs  # noqa: F401  (registers antsoccer/...)

    env = gym.make("antsoccer/Soccer5v5-v0", opponent="brian")        # one agent, whole side
    envs = gym.make_vec("antsoccer/Soccer5v5-v0", num_envs=64)        # compiled batch
    par = antsoccer.envs.soccer_parallel_env(opponent="brian")        # PettingZoo, 4 agents

(``gym.make("antsoccer.envs:antsoccer/Soccer5v5-v0")`` imports this module itself.)
Every env takes the options of :class:`~antsoccer.envs.batch.EnvConfig`; see
``docs/envs.md`` for the env cards.  Gymnasium and PettingZoo are optional: the env
classes are loaded on first use, with the pip command in the error when a package is
missing.  Gymnasium 1.x has no plugin entry points, so registration happens here.
"""

from __future__ import annotations

import contextlib

from antsoccer.envs._deps import MissingDependency
from antsoccer.envs.batch import EnvConfig, GameBatch

#: id -> (default keyword arguments, one-line summary)
ENV_IDS = {
    "antsoccer/Soccer5v5-v0": (
        {}, "macro actions (the paper's five), the paper's state and rewards, vs BrianTeam"),
    "antsoccer/SoccerRaw5v5-v0": (
        {"control": "raw", "observation": "vector", "reward": "goals"},
        "raw control (heading, speed, kick) every tick, egocentric vectors, goal rewards"),
}

_LAZY = {
    "SoccerEnv": "antsoccer.envs.gym_env",
    "SoccerVectorEnv": "antsoccer.envs.gym_env",
    "SoccerParallelEnv": "antsoccer.envs.soccer_v0",
}

__all__ = ["ENV_IDS", "EnvConfig", "GameBatch", "MissingDependency", "SoccerEnv",
           "SoccerParallelEnv", "SoccerVectorEnv", "register_envs", "soccer_aec_env",
           "soccer_parallel_env"]


def register_envs() -> list[str]:
    """Register :data:`ENV_IDS` with Gymnasium (idempotent); returns the ids."""
    from antsoccer.envs import _deps

    gym = _deps.gymnasium()
    for env_id, (kwargs, _) in ENV_IDS.items():
        if env_id in gym.registry:
            continue
        gym.register(id=env_id, entry_point="antsoccer.envs.gym_env:SoccerEnv",
                     vector_entry_point="antsoccer.envs.gym_env:SoccerVectorEnv",
                     kwargs=dict(kwargs), disable_env_checker=False)
    return list(ENV_IDS)


def soccer_parallel_env(**kwargs):
    """PettingZoo Parallel env: each field player is an agent (see SoccerParallelEnv)."""
    from antsoccer.envs import soccer_v0

    return soccer_v0.parallel_env(**kwargs)


def soccer_aec_env(**kwargs):
    """The same game as a PettingZoo AEC env."""
    from antsoccer.envs import soccer_v0

    return soccer_v0.env(**kwargs)


def __getattr__(name):
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module 'antsoccer.envs' has no attribute {name!r}")


# gymnasium missing: the ids are registered by the first import after it is installed
with contextlib.suppress(MissingDependency):
    register_envs()
