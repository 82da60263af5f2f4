"""The import rule: nothing under antsoccer.teams imports antsoccer.match (the game loop
imports the teams, so a team importing it back would make a cycle)."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import antsoccer.teams

TEAMS = Path(antsoccer.teams.__file__).resolve().parent
MODULES = sorted(f"antsoccer.teams.{p.stem}" for p in TEAMS.glob("*.py") if p.stem != "__init__")


def _imported_names(path: Path) -> set[str]:
    """Every module an `import` / `from ... import` in the file names (absolute form)."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:  # relative: resolve against the teams package
                base = ".".join(["antsoccer", "teams"][: 3 - node.level] + [base]).rstrip(".")
            names.add(base)
            names.update(f"{base}.{a.name}" for a in node.names)
    return names


def test_no_teams_source_imports_match():
    bad = {p.name: sorted(n for n in _imported_names(p)
                          if n == "antsoccer.match" or n.startswith("antsoccer.match."))
           for p in TEAMS.glob("*.py")}
    assert not {k: v for k, v in bad.items() if v}


def test_importing_every_team_module_leaves_match_unloaded():
    """Indirect imports count too: a fresh interpreter imports all of antsoccer.teams."""
    code = ("import importlib, sys\n"
            f"for m in {MODULES!r}:\n"
            "    importlib.import_module(m)\n"
            "print(sorted(m for m in sys.modules if m.startswith('antsoccer.')))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    loaded = ast.literal_eval(out.strip().splitlines()[-1])
    assert "antsoccer.teams.braitenberg" in loaded  # the check does import the teams
    assert "antsoccer.match" not in loaded
