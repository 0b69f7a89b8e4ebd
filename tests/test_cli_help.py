"""Every command's ``--help`` reads as click's: ``VEHICLE``, ``TEXT``, ``[a|b]``, bare flags."""

from __future__ import annotations

import re

import pytest
import typer.main
from typer.testing import CliRunner

from hoverlta.cli.help import _type_name
from hoverlta.cli.main import app

runner = CliRunner()
ROOT = typer.main.get_command(app)
PYTHON_TYPE = re.compile(r"<(bool|str|int|float|path|list\[[^\]]*\]|[a-z_]+\|[a-z_|]+)>")
METAVAR = re.compile(r"^(TEXT|INTEGER|FLOAT|PATH|\[[a-z_]+(\|[a-z_]+)+\])(\.\.\.)?$")


def _commands(group=ROOT, path=()):
    """(path, click command) of every command and group under ``hoverlta``."""
    yield path, group
    for name, cmd in getattr(group, "commands", {}).items():
        yield from _commands(cmd, (*path, name))


ALL = list(_commands())


def _help(path):
    r = runner.invoke(app, [*path, "--help"], env={"COLUMNS": "200", "TERM": "dumb"})
    assert r.exit_code == 0, r.output
    return r.output


def _cells(line: str) -> list[str]:
    """The cells of one help-panel row, split on runs of two or more spaces."""
    return [c for c in re.split(r"\s{2,}", line.strip(" │|*")) if c]


def test_every_command_is_covered():
    names = {" ".join(p) for p, _ in ALL}
    assert {"", "analyze", "vehicles", "vehicles export", "sweep-plot", "rotor-curve"} <= names
    assert len(ALL) == 21  # with linearize, simulate, explore, control, hull-mesh (issues 14-17)


@pytest.mark.parametrize("path", [p for p, _ in ALL], ids=lambda p: " ".join(p) or "hoverlta")
def test_help_has_no_python_types_and_a_click_usage_line(path):
    cmd = dict(ALL)[path]
    text = _help(path)
    assert not PYTHON_TYPE.search(text), PYTHON_TYPE.search(text).group(0)
    usage = next(line for line in text.splitlines() if "Usage:" in line).split("Usage:")[1]
    assert usage.split()[: 1 + len(path)] == ["hoverlta", *path]
    assert "{" not in usage and "}" not in usage, usage
    ctx = cmd.make_context("hoverlta", [], resilient_parsing=True)
    for param in cmd.get_params(ctx):
        if param.param_type_name == "argument":
            name = param.name.upper()
            assert (name if param.required else f"[{name}]") in usage.split(), (name, usage)
            continue
        row = next(_cells(line) for line in text.splitlines() if param.opts[0] in _cells(line))
        opts = set(param.opts) | set(param.secondary_opts)
        after = [c for c in row if c not in opts]  # metavar (if any), help
        if param.is_flag:  # nothing to give: the next cell is the help text
            assert not METAVAR.match(after[0]), (param.opts, row)
        else:
            assert METAVAR.match(after[0]), (param.opts, row)


def test_type_names():
    assert _type_name("<str>") == "TEXT"
    assert _type_name("<list[str]>") == "TEXT"
    assert _type_name("<int>") == "INTEGER"
    assert _type_name("<table|json>") == "[table|json]"
    assert _type_name("<path>") == "PATH"


def test_missing_argument_is_named_as_in_the_usage_line():
    r = runner.invoke(app, ["analyze"], env={"COLUMNS": "200"})
    assert r.exit_code == 2
    assert "Missing argument 'VEHICLE'" in r.output
