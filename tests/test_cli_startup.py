"""The command line starts at once: importing it loads no numerics, plots or report code.

Each check runs in a fresh interpreter (``sys.modules`` of this test process holds whatever
other tests imported). The times themselves are measured by ``benchmarks/startup.py``.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys

import typer.main

from hoverlta.cli.main import app

#: every command of ``hoverlta`` (a command dropped or renamed must be noticed here)
COMMANDS = {
    "vehicles", "mass", "analyze", "draw", "check", "reproduce", "report", "response",
    "linearize", "simulate", "steady", "mix", "control", "rotor", "rotor-curve", "sweep",
    "sweep-plot", "explore", "hull-mesh",
}  # fmt: skip

#: what no command needs before it runs: heavy imports of only some commands
HEAVY = ("matplotlib", "dask", "pyarrow", "scipy.optimize", "scipy.linalg", "control")
#: the compiler of the core's loop kernels (hoverlta.core.jit): a batch of one runs them in
#: Python, so analysing one vehicle never pays numba's ~0.4 s load
COMPILER = ("numba", "llvmlite")


def _modules_after(code: str) -> set[str]:
    """The names in ``sys.modules`` of a fresh interpreter after running ``code``."""
    probe = code + "\nimport json, sys\nsys.stderr.write('\\n' + json.dumps(sorted(sys.modules)))"
    env = dict(os.environ, COLUMNS="100")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, env=env,
                          timeout=120)  # fmt: skip
    assert done.returncode == 0, done.stderr
    return set(json.loads(done.stderr.strip().splitlines()[-1]))


def _loaded(modules: set[str], names: tuple[str, ...]) -> list[str]:
    return sorted(n for n in names if n in modules)


def test_importing_the_cli_loads_no_heavy_module():
    modules = _modules_after("import hoverlta.cli.main")
    assert "hoverlta.cli.main" in modules and "typer" in modules  # the probe did run
    assert _loaded(modules, HEAVY + ("numpy", "scipy", "pint", "pydantic")) == []
    assert sorted(m for m in modules if m.startswith(("hoverlta.plotting", "hoverlta.report",
                                                      "hoverlta.core"))) == []  # fmt: skip


def test_analyze_json_loads_neither_plots_nor_optimisers_nor_pint():
    code = (
        "from hoverlta.cli.main import app\n"
        "try:\n    app(['analyze', 'trirotor', '--format', 'json'])\n"
        "except SystemExit as exc:\n    assert exc.code in (0, None), exc.code\n"
    )
    modules = _modules_after(code)
    assert "hoverlta.analysis.hover" in modules  # it did analyse
    assert _loaded(modules, HEAVY + COMPILER + ("scipy", "pint")) == []
    unneeded = ("hoverlta.plotting", "hoverlta.report", "hoverlta.analysis.mixing_design",
                "hoverlta.sweeps")  # fmt: skip
    assert sorted(m for m in modules if m.startswith(unneeded)) == []


def test_vehicles_lists_without_the_analysis_stack():
    code = (
        "from hoverlta.cli.main import app\n"
        "try:\n    app(['vehicles'])\n"
        "except SystemExit as exc:\n    assert exc.code in (0, None), exc.code\n"
    )
    modules = _modules_after(code)
    assert "hoverlta.model.catalogue" in modules  # it did list
    # (typer itself imports pydantic when it parses a command's parameters)
    assert _loaded(modules, HEAVY + ("numpy", "scipy", "pint")) == []
    assert "hoverlta.model.loader" not in modules


def test_help_lists_every_command():
    registered = set(typer.main.get_command(app).commands)
    assert registered == COMMANDS
    env = dict(os.environ, COLUMNS="200", TERM="dumb")
    done = subprocess.run([sys.executable, "-m", "hoverlta.cli.main", "--help"], env=env,
                          capture_output=True, text=True, timeout=120)  # fmt: skip
    assert done.returncode == 0, done.stderr
    listed = {line.strip(" │|").split()[0] for line in done.stdout.splitlines()
              if line.strip(" │|") and line.strip(" │|").split()[0] in COMMANDS}  # fmt: skip
    assert listed == COMMANDS, done.stdout
    # each with its one-line summary (the command's docstring), not a bare name
    for name, cmd in typer.main.get_command(app).commands.items():
        summary = cmd.get_short_help_str(limit=60)
        assert summary and summary[:30] in " ".join(done.stdout.split()), name


def test_responses_and_mixing_design_load_the_optimisers_only_when_they_optimise():
    modules = _modules_after(
        "import hoverlta.analysis.responses, hoverlta.analysis.mixing_design.design"
    )
    assert "hoverlta.analysis.mixing_design.design" in modules
    assert _loaded(modules, ("scipy.optimize", "matplotlib", "control", "dask", "pyarrow")) == []
