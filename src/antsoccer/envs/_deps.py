"""Optional dependencies of :mod:`antsoccer.envs`, imported lazily with a clear message."""

from __future__ import annotations

import importlib

PIP_ENVS = 'pip install "antsoccer[envs]"   (or: pip install gymnasium pettingzoo)'
PIP_RL = 'pip install "antsoccer[rl]"   (or: pip install torch stable-baselines3)'


class MissingDependency(ImportError):
    """An optional package the environments need is not installed; says what to install."""


def require(module: str, pip: str = PIP_ENVS, what: str = "the antsoccer environments"):
    """Import and return `module`, or raise :class:`MissingDependency` naming the pip command."""
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        top = module.split(".")[0]
        raise MissingDependency(
            f"{what} need the package {top!r}, which is not installed: {pip}") from exc


def gymnasium():
    return require("gymnasium")


def pettingzoo():
    return require("pettingzoo")
