"""Users' teams on the command line: ``--team-module FILE.py:Class`` and installed packages.

- ``--team-module FILE.py:Class`` (play, tournament, watch; repeatable) imports FILE.py
  and registers its :class:`~antsoccer.teams.base.Team` subclass ``Class`` under the
  class's ``name`` (``FILE.py`` alone: the one Team subclass the file defines).
- An installed package makes its teams playable by name with an entry point in the group
  ``antsoccer.teams``, e.g. in its ``pyproject.toml``::

      [project.entry-points."antsoccer.teams"]
      chasers = "mypackage.teams:Chasers"

  The entry point's name is the team's name; they are loaded the first time a name is
  not found among the built-in teams, and by ``antsoccer teams``.

Loading runs the user's code: only files and packages the user names or installed.
"""

from __future__ import annotations

import hashlib
import importlib.util
import inspect
import sys
from pathlib import Path

from antsoccer.errors import ConfigError, UnknownTeamError

ENTRY_POINT_GROUP = "antsoccer.teams"
_entry_points_loaded = False


def _team_classes(module) -> list[type]:
    from antsoccer.teams.base import Team

    return [obj for obj in vars(module).values()
            if inspect.isclass(obj) and issubclass(obj, Team) and obj is not Team
            and obj.__module__ == module.__name__]


def _check_class(cls, where: str) -> type:
    from antsoccer.teams.base import Team

    if not (inspect.isclass(cls) and issubclass(cls, Team)):
        raise ConfigError(f"{where} is not a subclass of antsoccer.Team")
    return cls


def _register(cls: type, name: str, where: str):
    from antsoccer.teams import registry

    key = name.strip().lower()
    if not key or "," in key or any(c.isspace() for c in key):
        raise ConfigError(f"{where}: team name {name!r} must be one word without commas")
    existing = registry._REGISTRY.get(registry._ALIASES.get(key, ""))
    if existing is not None and existing.python_class is not cls:
        if existing.python_class is None:
            raise ConfigError(f"{where}: team name {key!r} is a built-in team's; give the "
                              "class another `name`")
        if existing.python_class.__qualname__ != cls.__qualname__:
            raise ConfigError(f"{where}: team name {key!r} is already taken by "
                              f"{existing.python_class.__qualname__}")
    return registry.register_python_team(cls, name=key)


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
        cls = _check_class(getattr(module, cls_name), f"{where}: {cls_name}")
    else:
        classes = _team_classes(module)
        if len(classes) != 1:
            names = ", ".join(c.__name__ for c in classes) or "none"
            raise ConfigError(f"{where}: name the class (FILE.py:Class); Team subclasses in "
                              f"{path}: {names}")
        cls = classes[0]
    return _register(cls, getattr(cls, "name", "") or cls.__name__, where)


def load_team_modules(texts) -> list:
    """Every ``--team-module`` value (None or a list); returns their TeamSpecs."""
    return [load_team_module(t) for t in (texts or ())]


def _entry_points():
    from importlib.metadata import entry_points

    return list(entry_points(group=ENTRY_POINT_GROUP))


def load_entry_point_teams(only: str | None = None) -> None:
    """Register the teams of installed packages (group ``antsoccer.teams``): the one named
    `only`, or all of them.  A broken entry point named `only` is an error; others are
    skipped (they belong to packages the user is not asking about)."""
    global _entry_points_loaded
    if only is None and _entry_points_loaded:
        return
    for ep in _entry_points():
        if only is not None and ep.name.strip().lower() != only.strip().lower():
            continue
        where = f"team {ep.name!r} (entry point {ep.value} of group {ENTRY_POINT_GROUP})"
        try:
            cls = ep.load()
            _register(_check_class(cls, where), ep.name, where)
        except ConfigError:
            if only is not None:
                raise
        except Exception as exc:
            if only is not None:
                raise UnknownTeamError(f"{where} cannot be loaded: {type(exc).__name__}: "
                                       f"{exc}".replace("\n", " ")) from None
    if only is None:
        _entry_points_loaded = True
