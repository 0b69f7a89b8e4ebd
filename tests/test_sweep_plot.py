"""``hoverlta sweep-plot``: the common pictures of sweep results, PNG and SVG, and bad input."""

import io

import pytest
from typer.testing import CliRunner

from hoverlta.cli.main import app
from hoverlta.sweeps.limits import parse_limit
from hoverlta.sweeps.parse import read_sweep_text
from hoverlta.sweeps.runner import run_sweep

SPEC = """
[sweep]
name = "plot test"
seed = 4
samples = 3

[[parameters]]
name = "vehicle"
values = ["birotor", "quadrotor"]

[[parameters]]
name = "payload"
start = "0 lbf"
stop = "12000 lbf"
num = 7

[[parameters]]
name = "Z_B"
values = ["20 ft", "28 ft"]

[[parameters]]
name = "rotor.z"
distribution = "uniform"
low = "6 ft"
high = "11 ft"
"""


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    d = tmp_path_factory.mktemp("plots")
    run_sweep(read_sweep_text(SPEC, "p.toml"), d / "r.parquet")
    return d / "r.parquet"


CASES = [
    ["--x", "payload", "--color", "vehicle"],
    ["--x", "payload", "--y", "Z_B", "--where", "vehicle==quadrotor"],
    ["--x", "payload", "--kind", "control", "--color", "vehicle"],
    ["--x", "payload", "--y", "Z_B", "--kind", "feasible", "--where", "vehicle==quadrotor",
     "--limit", "pitch_damping_ratio>=0.015", "--limit", "roll_damping_ratio>=0.05"],
    ["--x", "payload", "--kind", "feasible", "--limit", "pitch_damping_ratio>=0.015"],
    ["--x", "payload", "--kind", "thrust_margin", "--color", "Z_B"],
]  # fmt: skip


@pytest.mark.parametrize("args", CASES, ids=["modes-1d", "modes-2d", "control", "feasible-2d",
                                             "feasible-1d", "column"])  # fmt: skip
@pytest.mark.parametrize("fmt", ["png", "svg"])
def test_plots_are_written(results, args, fmt, tmp_path):
    out = tmp_path / f"fig.{fmt}"
    r = CliRunner().invoke(app, ["sweep-plot", str(results), *args, "--out", str(out)])
    assert r.exit_code == 0, r.output
    data = out.read_bytes()
    assert len(data) > 10_000
    assert data[:8] == b"\x89PNG\r\n\x1a\n" if fmt == "png" else b"<svg" in data[:2000]
    if fmt == "svg":
        text = data.decode()
        assert "payload [lbf]" in text  # labelled axis, the bundled vehicles' US units
        assert "plot test" in text  # title
    assert not list(tmp_path.glob(".*.tmp"))


def test_default_output_next_to_results(results):
    r = CliRunner().invoke(app, ["sweep-plot", str(results), "--x", "payload"])
    assert r.exit_code == 0, r.output
    assert (results.parent / "r-modes-payload.png").exists()


def test_limits_parse_with_units():
    units = {"Z_B": "m", "pitch_period": "s", "payload": "kg"}
    lim = parse_limit("Z_B==24 ft", units)
    assert lim.column == "Z_B" and lim.op == "==" and lim.value == pytest.approx(7.3152)
    assert parse_limit("pitch_period <= 0.5 min", units).value == pytest.approx(30.0)
    assert parse_limit("payload>=1000", units).value == 1000.0


@pytest.mark.parametrize(
    "args,words",
    [
        (["--x", "payload", "--kind", "feasible", "--limit", "pitch_damping>=0.05"],
         "no column 'pitch_damping'"),
        (["--x", "payload", "--kind", "feasible", "--limit", "pitch_damping_ratio=>0.05"],
         "COLUMN OP VALUE"),
        (["--x", "payload", "--kind", "feasible"], "at least one limit"),
        (["--x", "paylod"], "no column 'paylod'"),
        (["--x", "payload", "--kind", "bode"], "--kind"),
        (["--x", "payload", "--where", "Z_B>=100 ft"], "no variant"),
        (["--x", "payload", "--format", "jpg"], "png or svg"),
        (["--x", "payload", "--kind", "feasible", "--limit", "Z_B>=3 kg"], "cannot read"),
    ],
)  # fmt: skip
def test_bad_plot_requests_exit_2(results, args, words):
    r = CliRunner().invoke(app, ["sweep-plot", str(results), *args])
    assert r.exit_code == 2, r.output
    assert words in r.output and "Traceback" not in r.output


def test_missing_results_file(tmp_path):
    r = CliRunner().invoke(app, ["sweep-plot", str(tmp_path / "none.parquet"), "--x", "payload"])
    assert r.exit_code == 2 and "no such file" in r.output


@pytest.mark.parametrize("kind", ["modes", "control", "feasible", "thrust_margin"])
def test_user_text_in_sweep_plots_is_literal(results, kind):
    """A title (like sweep and column names, selections and text values) is the user's text:
    '$x^' and '$\\alpha$' are drawn as typed, never as mathtext (which failed to parse)."""
    from matplotlib.cbook import is_math_text
    from matplotlib.text import Text

    from hoverlta.plotting.sweep.figure import sweep_figure

    title = "$x^ $\\alpha$ [/] <b>"
    limits = ["pitch_damping_ratio>=0.015"] if kind == "feasible" else None
    fig = sweep_figure(results, x="payload", kind=kind, title=title, limits=limits)
    texts = [t.get_text() for t in fig.findobj(Text) if t.get_text()]
    assert any("\\$x^ \\$\\alpha\\$ [/] <b>" in t for t in texts)
    assert not [t for t in texts if is_math_text(t)]
    fig.savefig(io.BytesIO(), format="png")  # draws
