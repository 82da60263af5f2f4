"""Regenerate the packaged trained table (``antsoccer/data/braitenberg_trained.json``).

``python -m antsoccer.experiments.packaged [--out FILE] [--check] [--param NAME=VALUE]``
trains the learning team with the default :class:`~antsoccer.learning.config.LearnerConfig`
(changed by any ``--param``) on training seed :data:`SEED` through :data:`CURRICULUM`
(two-minute games; game i of the run has seed ``game_seed("stability", SEED, i)``, so the
table is the stability study's final unit of that seed after its BrianTeam stage) and
writes it with its provenance.  A frozen team fields its ``policy``, the running average
of Q over the last ~300 games.  The same package version on the same machine writes the
same file, bit for bit; ``--check`` compares instead of writing and exits 1 on a
difference.
"""

from __future__ import annotations

import sys
from pathlib import Path

from antsoccer import __version__
from antsoccer.errors import ConfigError
from antsoccer.experiments.ablation import MATCH, _Parser
from antsoccer.experiments.curriculum import game_seed
from antsoccer.learning.config import LearnerConfig
from antsoccer.learning.packaged import packaged_path
from antsoccer.training import play_game

SEED = 1000  #: fixed before any result was seen: the first seed of the stability study's final set
CURRICULUM = (("empty", 300), ("null", 300), ("brian", 1500))
COMMAND = "python -m antsoccer.experiments.packaged"


def train(seed: int = SEED, curriculum=CURRICULUM, config: LearnerConfig | None = None):
    """The learning team after the curriculum (a LearningTeam)."""
    from antsoccer.teams.braitenberg import LearningTeam

    team = LearningTeam(config or LearnerConfig())
    index = 0
    for opponent, n in curriculum:
        for _ in range(n):
            play_game(team, opponent, seed=game_seed("stability", seed, index), config=MATCH)
            index += 1
    return team


def packaged_table(seed: int = SEED, curriculum=CURRICULUM, params=()):
    """The ExperienceTable of :func:`train` (the defaults changed by ``--param`` strings)
    with its provenance."""
    config = LearnerConfig().with_params(params)
    table = train(seed, curriculum, config).experience_table()
    command = " ".join([COMMAND, *(f"--param {p}" for p in params)])
    table.provenance = {
        "command": command, "package_version": __version__, "training_seed": seed,
        "game_seeds": 'game i of the run: game_seed("stability", training_seed, i)',
        "curriculum": [[o, n] for o, n in curriculum], "length_s": MATCH.rules.length_s,
        "games": sum(n for _, n in curriculum),
        "plays": "frozen and greedy (K = 0) on the policy (the running average of Q)",
    }
    return table


def main(argv=None) -> int:
    ap = _Parser(prog=COMMAND, description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=None, help="where to write (default: the package's file, "
                    f"{packaged_path()})")
    ap.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                    help="train a changed learner instead (the file records the command)")
    ap.add_argument("--check", action="store_true",
                    help="compare with the file instead of writing it; exit 1 if they differ")
    a = ap.parse_args(argv)
    out = Path(a.out) if a.out else packaged_path()
    try:
        table = packaged_table(params=a.param)
    except ConfigError as exc:
        ap.error(f"--param: {exc}")
    if a.check:
        import json

        same = out.is_file() and json.loads(out.read_text()) == json.loads(
            json.dumps(table.to_dict()))
        print(f"{out}: {'the same' if same else 'DIFFERENT'}")
        return 0 if same else 1
    table.save(out)
    print(f"wrote {out} ({table.games_played} games, seed {SEED})", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
