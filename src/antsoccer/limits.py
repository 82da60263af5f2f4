"""Bounds on what the command line accepts, and argparse types that enforce them.

Each limit is far above any real use and below what would exhaust this kind of machine
(2 cores, 24 GiB); a value outside is refused with one line naming the limit, before any
work.
"""

from __future__ import annotations

import argparse
import os

#: seeds are Java ``long`` values used as they are; negative ones are not offered
MAX_SEED = 2**63 - 1
#: simulated seconds of one game (TeamBots' standard game is 600 s)
MAX_GAME_SECONDS = 3600.0
#: games of one command (play, train, tournament per pair, reproduce/sweep per stage)
MAX_GAMES = 1_000_000
#: independent seeds of reproduce / sweep
MAX_SEEDS = 1000
#: rendered image width in pixels (an 8K frame)
MAX_WIDTH = 7680
MIN_WIDTH = 64
#: frames of one animation (a 600 s game at 20 fps is 12,000)
MAX_FRAMES = 20_000
#: bytes held in memory for one animation's frames (GIF frames are kept until written)
MAX_ANIMATION_BYTES = 4 * 2**30


def cpu_count() -> int:
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:
        return max(1, os.cpu_count() or 1)


def max_workers() -> int:
    """Worker processes on this machine: 4 per core (more only queue for the cores)."""
    return 4 * cpu_count()


def _int(text: str, what: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None


def bounded_int(low: int, high: int, what: str = "an integer", why: str = ""):
    """An argparse type: an integer in low..high (the message names both and `why`)."""
    def parse(text: str) -> int:
        value = _int(text, what)
        if low == 1 and value < 1:
            raise argparse.ArgumentTypeError(f"expected a positive integer, got {value}")
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(
                f"must be in {low:,}..{high:,}{' (' + why + ')' if why else ''}, got {value:,}")
        return value
    parse.__name__ = what.replace(" ", "_")  # argparse names the type in some messages
    return parse


def seed(text: str) -> int:
    """A game seed: 0..2**63-1."""
    value = _int(text, "a seed (an integer)")
    if not 0 <= value <= MAX_SEED:
        raise argparse.ArgumentTypeError(f"seed must be in 0..2**63-1, got {value}")
    return value


def game_seconds(text: str) -> float:
    """A game length in simulated seconds: > 0 and at most MAX_GAME_SECONDS."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a game length in seconds, got {text!r}"
                                         ) from None
    if not value > 0:  # also refuses NaN
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text}")
    if not value <= MAX_GAME_SECONDS:
        raise argparse.ArgumentTypeError(
            f"game length must be in (0, {MAX_GAME_SECONDS:g}] seconds (TeamBots' standard "
            f"game is 600), got {text}")
    return value


games = bounded_int(1, MAX_GAMES, "a number of games")
seeds = bounded_int(1, MAX_SEEDS, "a number of seeds")
width = bounded_int(MIN_WIDTH, MAX_WIDTH, "an image width in pixels")


def workers(text: str) -> int:
    """Worker processes: 1 .. 4 x the cores of this machine."""
    value = _int(text, "a number of worker processes")
    cap = max_workers()
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {value}")
    if value > cap:
        raise argparse.ArgumentTypeError(
            f"must be in 1..{cap} (4 per core on this {cpu_count()}-core machine), got {value}")
    return value


def check_seed_range(first: int, count: int, option: str = "--seed") -> None:
    """Game i uses seed first+i: the last one must still be a valid seed."""
    from antsoccer.errors import ConfigError

    if first + count - 1 > MAX_SEED:
        raise ConfigError(f"{option} {first} with {count} games runs past the largest seed "
                          f"2**63-1; give a smaller {option}")


def names_list(text: str, option: str, what: str = "team names") -> list[str]:
    """A comma-separated list that must not be empty."""
    from antsoccer.errors import ConfigError

    items = [t.strip() for t in str(text).split(",") if t.strip()]
    if not items:
        raise ConfigError(f"{option} is empty; give one or more {what}, comma separated")
    return items
