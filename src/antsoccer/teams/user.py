"""Users' teams on the command line: ``--team-module FILE.py:Class`` and installed packages.

- ``--team-module FILE.py:Class`` (play, tournament, watch; repeatable) imports FILE.py
  and registers its :class:`~antsoccer.teams.base.Team` subclass ``Class`` under the
  class's ``name`` (``FILE.py`` alone: the one Team subclass the file defines).
- An installed package makes its teams playable by name with an entry point in the group
  ``antsoccer.teams``, e.g. in its ``pyproject.toml``::

      [project.entry-points."antsoccer.teams"]
      chasers = "mypackage.teams:Chasers"

  The entry point's name is the team's name; they are loaded the first time a name is
  not found among the built-in teams, and by ``antsoccer teams``
  (:func:`antsoccer.teams.registry.load_entry_point_teams`).

Loading runs the user's code: only files and packages the user names or installed.
"""

from __future__ import annotations

import hashlib
import importlib.util
import inspect
import sys
from pathlib import Path

from antsoccer.errors import ConfigError
from antsoccer.teams.registry import check_team_class, register_user_team


def _team_classes(module) -> list[type]:
    from antsoccer.teams.base import Team

    return [obj for obj in vars(module).values()
            if inspect.isclass(obj) and issubclass(obj, Team) and obj is not Team
            and obj.__module__ == module.__name__]


def load_team_module(text: str):
    """Import ``FILE.py[:Class]`` and register its team; returns the TeamSpec."""
    file, _, cls_name = str(text).rpartition(":") if ":" in str(text) else (text, "", "")
    path = Path(file)
    where = f"--team-module {text}"
    if path.suffix != ".py" or not path.is_file():
        raise ConfigError(f"{where}: expected FILE.py:Class with an existing Python file")
    digest = hashlib.sha1(str(path.resolve()).encode()).hexdigest()[:12]
    mod_name = f"antsoccer_user_team_{digest}"
    module = sys.modules.get(mod_name)
    if module is None:
        spec = importlib.util.spec_from_file_location(mod_name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[mod_name] = module
        try:
            spec.loader.exec_module(module)
        except Exception as exc:  # the user's code: say what failed, in one line
            del sys.modules[mod_name]
            raise ConfigError(f"{where}: importing {path} failed: {type(exc).__name__}: "
                              f"{exc}".replace("\n", " ")) from None
    if cls_name:
        if not hasattr(module, cls_name):
            found = ", ".join(c.__name__ for c in _team_classes(module)) or "none"
            raise ConfigError(f"{where}: {path} defines no {cls_name!r} (Team subclasses "
                              f"there: {found})")
        cls = check_team_class(getattr(module, cls_name), f"{where}: {cls_name}")
    else:
        classes = _team_classes(module)
        if len(classes) != 1:
            names = ", ".join(c.__name__ for c in classes) or "none"
            raise ConfigError(f"{where}: name the class (FILE.py:Class); Team subclasses in "
                              f"{path}: {names}")
        cls = classes[0]
    return register_user_team(cls, getattr(cls, "name", "") or cls.__name__, where)


def load_team_modules(texts) -> list:
    """Every ``--team-module`` value (None or a list); returns their TeamSpecs."""
    return [load_team_module(t) for t in (texts or ())]
