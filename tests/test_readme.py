"""README's quick start and CI run the same test command; every command the README and the
docs show is one the CLI accepts; the README stays short."""

import re
import shlex
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_ci_runs_the_quick_start_test_command():
    ci = (ROOT / ".ci" / "run").read_text().strip().splitlines()[-1].strip()
    readme = (ROOT / "README.md").read_text()
    quick = readme.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    blocks = [b.split("```", 1)[0].strip() for b in quick.split("```bash")[1:]]
    assert len(blocks) == 2
    assert blocks[1].endswith(ci), (blocks[1], ci)


# -- every command shown in the documentation is one the CLI accepts --------------------

DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")), ROOT / "tools" / "README.md"]
FENCE = re.compile(r"^```[^\n]*\n(.*?)^```", re.M | re.S)
SPAN = re.compile(r"`(antsoccer [^`]+)`")
SHELL = re.compile(r"\s(?:&&|\|\||\||;|>|2>|#)\s")


def shown_commands(text: str) -> list[str]:
    """Every `antsoccer ...` command of a Markdown text: the lines of its code blocks (after
    a prompt, an environment assignment or another command's `&&`) and its inline code."""
    out = []
    for block in FENCE.findall(text):
        for line in block.splitlines():
            for part in re.split(r"&&|;", line):
                part = part.strip()
                while re.match(r"^[A-Z_]+=\S*\s", part):
                    part = part.split(None, 1)[1]
                if part.startswith("antsoccer "):
                    out.append(part)
    prose = FENCE.sub("", text)
    out += [" ".join(m.split()) for m in SPAN.findall(prose)]
    return [SHELL.split(" " + c)[0].strip() for c in out]


def test_shown_commands_finds_blocks_and_spans():
    text = ("Run `antsoccer play brian\nschema --games 2` or:\n\n```bash\n"
            "pip install -e . && antsoccer reproduce --quick  # a comment\n"
            "XDG_CACHE_HOME=/tmp/x antsoccer teams | head\n```\n`antsoccer.teams.market`")
    assert shown_commands(text) == ["antsoccer reproduce --quick", "antsoccer teams",
                                    "antsoccer play brian schema --games 2"]


@pytest.mark.parametrize("doc", DOCS, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_every_command_shown_is_accepted_by_the_cli(doc, capsys):
    from antsoccer.cli import build_parser

    parser = build_parser()
    commands = {a.dest for a in parser._subparsers._group_actions[0]._choices_actions}
    bad = []
    for command in shown_commands(doc.read_text()):
        args = shlex.split(command)[1:]
        if len(args) == 1 and args[0] in commands:
            continue  # a command named in prose ("`antsoccer sweep` plays ...")
        try:
            parser.parse_args(args)
        except SystemExit as exc:
            if exc.code:
                bad.append(f"{command}: {capsys.readouterr().err.strip()}")
    assert not bad, "\n".join(bad)


def test_the_readme_is_short():
    assert len((ROOT / "README.md").read_text().splitlines()) <= 250
