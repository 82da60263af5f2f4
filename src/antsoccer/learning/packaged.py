"""The trained table in the box: what ``braitenberg`` plays.

``antsoccer/data/braitenberg_trained.json`` is an experience-table file
(:mod:`antsoccer.learning.table`) trained by the default curriculum, with its
``provenance``: the command that regenerates it bit for bit
(``python -m antsoccer.experiments.packaged``), the training seed, the stages and game
counts, and the package version that wrote it.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from pathlib import Path

from antsoccer.errors import FileFormatError
from antsoccer.learning.table import ExperienceTable

FILE_NAME = "braitenberg_trained.json"


def packaged_path() -> Path:
    """Where the packaged table lies (inside the installed package)."""
    return Path(str(resources.files("antsoccer.data") / FILE_NAME))


@lru_cache(maxsize=1)
def packaged_table() -> ExperienceTable:
    """The packaged trained table, read and validated once per process."""
    path = packaged_path()
    if not path.is_file():
        raise FileFormatError(f"the packaged table {path} is missing (a broken install? "
                              "`python -m antsoccer.experiments.packaged` writes it)")
    return ExperienceTable.load(path)
