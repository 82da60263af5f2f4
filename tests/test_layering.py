"""The import graph of src/antsoccer: no cycle, and every import goes down the floors.

Every ``import`` and ``from ... import`` counts, at module level or inside a function
(a lazy import is still a dependency), and so does ``importlib.import_module`` of a
literal ``"antsoccer...."`` name (an f-string counts by its literal package part).

The floors, lowest first (a module may import its own floor and the ones below it).
They are those of shared/design/architecture.md (config <- sim <- behaviors <- teams <-
experiments/envs/cli, the viewer only reads), made exact where the code is:

- ``base``: what every floor uses and that knows no game: errors, the notices, limits,
  file writing (``fileio``), numba's cache lock and specialisation, worker counts, the
  packaged data and the recording format (``recording``: a file format, it knows no team).
- ``config``, with ``sim.formation`` (the kick-off spots a config is validated against;
  pure geometry that imports nothing of the sim).
- ``sim``: physics, sensing, the original's logs.
- ``behaviors`` and ``learning`` side by side: the learner's state encoding and rewards
  read the views that ``sim.sensing`` defines (architecture.md has learning on numpy alone;
  the code shows it needs the view's layout, and nothing of behaviors or teams).
- ``teams``.
- ``games``: the drivers that play games: ``match``, ``live`` (a game stepped from
  Python and its full recording), training, the process pool, verification, benchmarks,
  and ``sim.world`` (the Python handle on a world, whose ``World.decide`` asks a team).
- ``experiments``: curriculum, sweeps, the results store, reports.  They record games
  through ``live``/``match``, never through the viewer.
- ``viewer``: reads recordings and shows them (``watch`` plays through ``live``).
- ``envs``: Gymnasium/PettingZoo adapters; their rgb frames are drawn by the viewer.
- ``commands``: the CLI.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

import antsoccer
import antsoccer.teams

SRC = Path(antsoccer.__file__).resolve().parent
TEAMS = Path(antsoccer.teams.__file__).resolve().parent
#: every module of antsoccer.teams, subpackages (teams/market/) included
MODULES = sorted(
    ".".join(("antsoccer", "teams", *p.relative_to(TEAMS).with_suffix("").parts))
    .removesuffix(".__init__") for p in TEAMS.rglob("*.py") if p != TEAMS / "__init__.py")

#: floor name -> modules (a name covers its submodules); lowest first
FLOORS = (
    ("base", ("antsoccer.errors", "antsoccer.notice", "antsoccer.limits", "antsoccer.fileio",
              "antsoccer.cachelock", "antsoccer.specialise", "antsoccer.workers",
              "antsoccer.data", "antsoccer.recording")),
    ("config", ("antsoccer.config", "antsoccer.sim.formation")),
    ("sim", ("antsoccer.sim",)),
    ("behaviors and learning", ("antsoccer.behaviors", "antsoccer.learning")),
    ("teams", ("antsoccer.teams",)),
    ("games", ("antsoccer.match", "antsoccer.live", "antsoccer.training",
               "antsoccer.parallel", "antsoccer.verify", "antsoccer.breakdown",
               "antsoccer.bench", "antsoccer.sim.world")),
    ("experiments", ("antsoccer.experiments",)),
    ("viewer", ("antsoccer.viewer",)),
    ("envs", ("antsoccer.envs",)),
    ("commands", ("antsoccer.commands", "antsoccer.cli", "antsoccer.__main__")),
)
#: the package itself (``__version__``, the numba cache folder) is on the base floor; its
#: one upward import is the lazy re-export ``from antsoccer import Team`` (run only when
#: that attribute is asked for; ``teams.base`` never imports the package back)
ROOT_FLOOR = "base"
ALLOWED_UP = {("antsoccer", "antsoccer.teams.base")}


# -- the graph -------------------------------------------------------------------------

def module_files(src: Path) -> dict[str, tuple[Path, bool]]:
    """Dotted module name -> (file, is a package) for every .py file under `src`."""
    out = {}
    for path in src.rglob("*.py"):
        parts = list(path.relative_to(src.parent).with_suffix("").parts)
        is_pkg = parts[-1] == "__init__"
        out[".".join(parts[:-1] if is_pkg else parts)] = (path, is_pkg)
    return out


def _literal_module(call: ast.Call) -> str | None:
    """The module an ``importlib.import_module(...)`` call names, as far as it is literal
    (``f"antsoccer.teams.{name}"`` gives ``antsoccer.teams``)."""
    func = call.func
    name = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", None)
    if name != "import_module" or not call.args:
        return None
    arg = call.args[0]
    if isinstance(arg, ast.Constant) and isinstance(arg.value, str):
        return arg.value
    if isinstance(arg, ast.JoinedStr) and arg.values and isinstance(arg.values[0], ast.Constant):
        return str(arg.values[0].value).rpartition(".")[0] or None
    return None


def import_graph(src: Path) -> dict[str, dict[str, int]]:
    """module -> {imported module of the same package: first line}, every import counted.

    ``from P import N`` is an edge to ``P.N`` when that is a module, else to ``P``; a
    module's own parent packages (which Python imports first anyway) are not edges."""
    mods = module_files(src)
    top = src.name

    def resolve(name: str) -> str | None:
        while name and name not in mods:
            name = name.rpartition(".")[0]
        return name or None

    graph = {}
    for mod, (path, is_pkg) in mods.items():
        package = mod if is_pkg else mod.rpartition(".")[0]
        edges: dict[str, int] = {}
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    parts = package.split(".")
                    parts = parts[: len(parts) - node.level + 1]
                    base = ".".join(parts + ([base] if base else []))
                subs = [f"{base}.{a.name}" for a in node.names]
                names = [s for s in subs if s in mods]
                if len(names) < len(subs):
                    names.append(base)
            elif isinstance(node, ast.Call):
                lit = _literal_module(node)
                names = [lit] if lit else []
            for name in names:
                if name == top or name.startswith(top + "."):
                    target = resolve(name)
                    if target and target != mod and not mod.startswith(target + "."):
                        edges.setdefault(target, node.lineno)
        graph[mod] = edges
    return graph


def cycles(graph: dict[str, dict[str, int]]) -> list[list[str]]:
    """The strongly connected components of more than one module (each holds a cycle)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found = []

    def visit(v: str) -> None:  # Tarjan's algorithm
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                found.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def floor_of(module: str) -> int | None:
    if module == "antsoccer":
        return [name for name, _ in FLOORS].index(ROOT_FLOOR)
    best, best_len = None, -1
    for level, (_, names) in enumerate(FLOORS):
        for name in names:
            if (module == name or module.startswith(name + ".")) and len(name) > best_len:
                best, best_len = level, len(name)
    return best


def _describe(graph, comp):
    return "; ".join(f"{a} -> {b} (line {line})" for a in comp
                     for b, line in sorted(graph[a].items()) if b in comp)


# -- the rules -------------------------------------------------------------------------

GRAPH = import_graph(SRC)


def test_the_graph_sees_function_level_imports():
    """The parser itself: a lazy import inside a function is an edge (curriculum's own
    imports of the trainer are function-level)."""
    assert "antsoccer.training" in GRAPH["antsoccer.experiments.curriculum"]
    assert "antsoccer.teams.braitenberg" in GRAPH["antsoccer.teams.info"]  # in a function
    assert "antsoccer.commands" in GRAPH["antsoccer.cli"]  # importlib.import_module(f"...")


def test_no_import_cycle():
    found = cycles(GRAPH)
    assert not found, "import cycles: " + " | ".join(_describe(GRAPH, c) for c in found)


def test_every_module_has_a_floor():
    assert [m for m in GRAPH if floor_of(m) is None] == []


def test_imports_only_go_down_the_floors():
    up = [f"{a} ({FLOORS[floor_of(a)][0]}) -> {b} ({FLOORS[floor_of(b)][0]}), line {line}"
          for a, edges in sorted(GRAPH.items()) for b, line in sorted(edges.items())
          if floor_of(b) > floor_of(a) and (a, b) not in ALLOWED_UP]
    assert up == []


@pytest.mark.parametrize("low", ["antsoccer.fileio", "antsoccer.recording", "antsoccer.teams",
                                 "antsoccer.learning", "antsoccer.experiments"])
def test_low_floors_reach_no_experiments_viewer_or_cli(low):
    """Followed through the whole graph (not only direct imports): what the low floors load,
    at any depth, holds no experiments (for all but experiments), viewer or command."""
    high = ["antsoccer.viewer", "antsoccer.commands", "antsoccer.cli"]
    if low != "antsoccer.experiments":
        high.append("antsoccer.experiments")
    start = [m for m in GRAPH if m == low or m.startswith(low + ".")]
    seen, todo = set(start), list(start)
    while todo:
        for nxt in GRAPH[todo.pop()]:
            if nxt not in seen:
                seen.add(nxt)
                todo.append(nxt)
    assert sorted(m for m in seen if any(m == h or m.startswith(h + ".") for h in high)) == []


def test_the_checks_catch_a_lazy_cycle_and_an_upward_import(tmp_path):
    """A toy package: `low` imports `high` inside a function, `high` imports `low`."""
    pkg = tmp_path / "toy"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "low.py").write_text("def f():\n    from toy.high import g\n    return g\n")
    (pkg / "high.py").write_text("from . import low\n\ndef g():\n    return low\n")
    graph = import_graph(pkg)
    assert graph["toy.low"] == {"toy.high": 2} and graph["toy.high"] == {"toy.low": 1}
    assert cycles(graph) == [["toy.high", "toy.low"]]


# -- the original rule: the teams never import the game loop ---------------------------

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
    bad = {p.relative_to(TEAMS).as_posix():
           sorted(n for n in _imported_names(p)
                  if n == "antsoccer.match" or n.startswith("antsoccer.match."))
           for p in TEAMS.rglob("*.py")}
    assert "market/kernel.py" in bad  # teams/market/ is looked at too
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
