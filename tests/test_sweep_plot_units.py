"""``hoverlta sweep-plot`` units: every axis, colour bar and legend in the base vehicle's
display units (US for the bundled vehicles), ``--units``, units stored with the results
(Parquet metadata, CSV sidecar), old files without them, and ``--where`` with units."""

import json
import math

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from typer.testing import CliRunner

from hoverlta.cli.main import app
from hoverlta.model.display import SI_UNIT, to_display
from hoverlta.plotting.sweep.figure import sweep_figure
from hoverlta.sweeps.columns import EXTRA_KINDS, column_kind
from hoverlta.sweeps.display_units import display_unit_of, format_value
from hoverlta.sweeps.parse import read_sweep_text
from hoverlta.sweeps.runner import run_sweep
from hoverlta.sweeps.store import units_sidecar
from hoverlta.sweeps.variants import columns

TWIST = """
[sweep]
name = "twist units"
base = "birotor"

[[parameters]]
name = "rotor.twist"
values = ["0 deg", "6.5 deg", "13 deg"]

[[parameters]]
name = "payload"
start = "0 lbf"
stop = "14000 lbf"
step = "3500 lbf"
"""

RANDOM = """
[sweep]
name = "random CB"
base = "quadrotor"
samples = 40
seed = 3

[[parameters]]
name = "payload"
values = ["2000 lbf", "8000 lbf"]

[[parameters]]
name = "Z_B"
distribution = "uniform"
low = "20 ft"
high = "28 ft"
"""


@pytest.fixture(scope="module")
def twist(tmp_path_factory):
    d = tmp_path_factory.mktemp("units")
    spec = read_sweep_text(TWIST, "twist.toml")
    run_sweep(spec, d / "t.csv")
    run_sweep(spec, d / "t.parquet")
    return d


@pytest.fixture(scope="module")
def random_cb(tmp_path_factory):
    d = tmp_path_factory.mktemp("random")
    run_sweep(read_sweep_text(RANDOM, "r.toml"), d / "r.parquet")
    return d / "r.parquet"


def texts(fig) -> list[str]:
    """Every piece of text of a figure: titles, axis labels, legends, notes."""
    out = [fig._suptitle.get_text()] if fig._suptitle is not None else []
    for ax in fig.axes:
        out += [ax.get_title(), ax.get_title(loc="left"), ax.get_xlabel(), ax.get_ylabel()]
        out += [t.get_text() for t in ax.texts]
        if ax.get_legend() is not None:
            out += [t.get_text() for t in ax.get_legend().get_texts()]
    for leg in fig.legends:
        out += [t.get_text() for t in leg.get_texts()]
    return [t for t in out if t]


def xlabels(fig) -> set[str]:
    return {ax.get_xlabel() for ax in fig.axes if ax.get_xlabel()}


# --------------------------------------------------------------------------- the review case


@pytest.mark.parametrize("name", ["t.csv", "t.parquet"])
def test_modes_in_us_units_with_units_in_the_legend(twist, name):
    """The reviewer's case: payload was labelled [-] (values in kg), the twist 0.1134."""
    fig = sweep_figure(twist / name, x="payload", color="rotor.twist")
    assert xlabels(fig) == {"payload [lbf]"}
    legend = [t.get_text() for t in fig.axes[1].get_legend().get_texts()]
    assert legend == ["rotor.twist = 0 deg", "rotor.twist = 6.5 deg", "rotor.twist = 13 deg"]
    assert not any("[-]" in t and "payload" in t for t in texts(fig))
    # the points are the payloads of the file, shown in lbf
    x = fig.axes[0].get_lines()[0].get_xdata()
    assert np.allclose(x, [0, 3500, 7000, 10500, 14000])


def test_units_option_si(twist):
    fig = sweep_figure(twist / "t.csv", x="payload", color="rotor.twist", units="si")
    assert xlabels(fig) == {"payload [kg]"}
    x = fig.axes[0].get_lines()[0].get_xdata()
    assert x[-1] == pytest.approx(14000 * 4.4482216152605 / 9.80665)
    legend = [t.get_text() for t in fig.axes[1].get_legend().get_texts()]
    assert "rotor.twist = 6.5 deg" in legend  # angles in degrees in SI too


def test_svg_text_carries_the_units(twist, tmp_path):
    out = tmp_path / "f.svg"
    r = CliRunner().invoke(
        app,
        ["sweep-plot", str(twist / "t.csv"), "--x", "payload", "--color", "rotor.twist",
         "--out", str(out)],
    )  # fmt: skip
    assert r.exit_code == 0, r.output
    text = out.read_text()
    assert "payload [lbf]" in text and "rotor.twist = 6.5 deg" in text
    assert "payload [-]" not in text and "0.1134" not in text
    r = CliRunner().invoke(
        app,
        ["sweep-plot", str(twist / "t.csv"), "--x", "payload", "--units", "si",
         "--out", str(out)],
    )  # fmt: skip
    assert r.exit_code == 0, r.output
    assert "payload [kg]" in out.read_text()


def test_control_power_per_degree_as_analyze(twist):
    fig = sweep_figure(twist / "t.parquet", x="payload", kind="control", color="rotor.twist")
    ylabels = [ax.get_ylabel() for ax in fig.axes]
    assert ylabels == [
        "[ft/s² per deg]",
        "[deg/s² per deg]",
        "[deg/s² per deg]",
        "[deg/s² per deg]",
        "[lbf]",
    ]
    # w_dot per degree of collective in ft/s^2/deg: the SI value per rad converted
    t = pq.read_table(twist / "t.parquet").to_pydict()
    twist_col, payload_col = np.array(t["rotor.twist"]), np.array(t["payload"])
    k = np.flatnonzero(np.isclose(twist_col, math.radians(6.5)) & (payload_col > 0))[0]
    shown = fig.axes[0].get_lines()[1].get_ydata()[1]
    assert shown == pytest.approx(to_display(t["collective_w_dot"][k], "accel_per_angle", "us")[0])
    # the birotor cannot form the differential longitudinal collective: said, not left blank
    assert any("cannot form this mixing" in t.get_text() for t in fig.axes[1].texts)
    fig = sweep_figure(twist / "t.parquet", x="payload", kind="control", units="si")
    ylabels = [ax.get_ylabel() for ax in fig.axes]
    assert ylabels[0] == "[m/s² per deg]" and ylabels[-1] == "[N]"


def test_maps_label_colour_bars_with_units(twist):
    fig = sweep_figure(twist / "t.parquet", x="payload", y="rotor.twist", kind="control")
    labels = set(texts(fig))
    assert {"payload [lbf]", "rotor.twist [deg]", "[ft/s² per deg]", "[lbf]"} <= labels
    fig = sweep_figure(twist / "t.parquet", x="payload", y="rotor.twist", kind="rotor1_thrust")
    assert "rotor1_thrust [lbf]" in texts(fig)
    fig = sweep_figure(twist / "t.parquet", x="payload", y="rotor.twist", kind="shaft_power")
    assert "shaft_power [hp]" in texts(fig)


def test_feasible_limits_shown_in_display_units(twist):
    fig = sweep_figure(
        twist / "t.parquet",
        x="payload",
        y="rotor.twist",
        kind="feasible",
        limits=["rotor1_collective>=0.1", "roll_damping_ratio>=0.03"],
    )
    shown = " ".join(texts(fig))
    assert "rotor1_collective>=5.73 deg" in shown  # 0.1 rad (bare: SI) shown in degrees
    assert "roll_damping_ratio>=0.03" in shown
    assert "payload [lbf]" in shown and "rotor.twist [deg]" in shown
    fig = sweep_figure(
        twist / "t.parquet", x="payload", kind="feasible", limits=["rotor1_thrust>=10000 lbf"]
    )
    assert "share of variants meeting rotor1_thrust>=10000 lbf" in fig.axes[0].get_title()


# --------------------------------------------------------------------------- --where with units


@pytest.mark.parametrize(
    "where,shown",
    [
        ("payload==7000 lbf", "payload = 7000 lbf"),
        ("payload==3175 kg", "payload = 7000 lbf"),  # a mass snaps to the same grid value
        ("rotor.twist==6.5 deg", "rotor.twist = 6.5 deg"),
        ("rotor.twist==0.11345", "rotor.twist = 6.5 deg"),  # bare: SI (rad)
    ],
)
def test_where_with_units(twist, where, shown):
    fig = sweep_figure(twist / "t.csv", x="payload", where=[where], kind="rotor_load")
    assert shown in fig.axes[0].get_title()


def test_where_selects_the_right_rows(twist):
    fig = sweep_figure(
        twist / "t.parquet", x="rotor.twist", where=["payload==7000 lbf"], kind="mass"
    )
    line = fig.axes[0].get_lines()[0]
    assert np.allclose(line.get_xdata(), [0, 6.5, 13])
    assert fig.axes[0].get_ylabel() == "mass [slug]"


@pytest.mark.parametrize(
    "args,words",
    [
        (["--where", "payload==5000 ft"], "--where: payload: cannot read '5000 ft'"),
        (["--where", "rotor.twist==3 kg"], "--where: rotor.twist: cannot read '3 kg'"),
        (["--where", "payload==7000 lbf", "--kind", "feasible", "--limit", "pitch_period<=2 ft"],
         "--limit: pitch_period: cannot read '2 ft'"),
        (["--where", "payloads==5000 lbf"], "--where: no column 'payloads'"),
        (["--color", "twist"], "--color: no column 'twist'"),
        (["--kind", "feasible", "--limit", "roll_damping_ratio=0.03"], "--limit: cannot read"),
        (["--units", "imperial"], "--units"),
    ],
)  # fmt: skip
def test_bad_units_exit_2(twist, args, words):
    r = CliRunner().invoke(app, ["sweep-plot", str(twist / "t.csv"), "--x", "payload", *args])
    assert r.exit_code == 2, r.output
    assert words in r.output and "Traceback" not in r.output
    if args[0] != "--units":
        assert len(r.output.strip().splitlines()) == 1, r.output


def test_unknown_column_names_the_parameters(twist):
    r = CliRunner().invoke(app, ["sweep-plot", str(twist / "t.csv"), "--x", "paylod"])
    assert r.exit_code == 2
    assert "did you mean 'payload'" in r.output and "rotor.twist, payload" in r.output


# --------------------------------------------------------------------------- stored units


def test_units_stored_with_the_results(twist):
    schema = pq.read_schema(twist / "t.parquet")
    assert schema.metadata[b"hoverlta.display_units"] == b"us"
    kinds = {f.name: f.metadata[b"kind"].decode() for f in schema}
    assert kinds["payload"] == "weight" and kinds["rotor.twist"] == "angle"
    assert kinds["collective_w_dot"] == "accel_per_angle"
    assert kinds["differential_cyclic_r_dot"] == "angaccel_per_angle"
    side = json.loads(units_sidecar(twist / "t.csv").read_text())
    assert side["display_units"] == "us" and side["sweep"]["name"] == "twist units"
    assert side["columns"]["payload"] == {
        "unit": "kg",
        "kind": "weight",
        "description": "parameter: payload at the CG",
    }
    assert set(side["columns"]) == set(schema.names)
    assert not list(twist.glob(".*tmp*"))


def test_every_column_has_a_kind_and_the_names_give_the_same():
    spec = read_sweep_text(TWIST.replace('base = "birotor"', 'base = "quadrotor"'), "q.toml")
    for c in columns(spec):
        assert c.kind in SI_UNIT or c.kind in EXTRA_KINDS, c
        assert column_kind(c.name) == c.kind, c.name  # old files: kinds from the names


def test_display_units_agree_with_analyze_tables():
    for kind in SI_UNIT:
        for system in ("si", "us"):
            f, unit = display_unit_of(kind, system)
            value, expected = to_display(2.0, kind, system)
            assert value == pytest.approx(2.0 * f) and unit == (expected or "-")
    assert display_unit_of("weight", "us")[1] == "lbf"
    assert 1000.0 * display_unit_of("weight", "us")[0] == pytest.approx(2204.62, rel=1e-5)
    assert display_unit_of("per_length_time", "us") == (pytest.approx(0.3048), "rad/(s ft)")
    assert display_unit_of(None, "us") == (1.0, "SI")
    assert format_value(6.499999999, "deg") == "6.5 deg"
    assert format_value(14000.0, "lbf") == "14000 lbf"
    assert format_value(0.11344640, "") == "0.1134"
    assert format_value(2.5e-5, "1/s") == "2.5e-05 1/s"
    assert format_value(-10.0, "ft") == "-10 ft"


# --------------------------------------------------------------------------- old files


def test_old_csv_without_sidecar(twist, tmp_path):
    """A CSV without its sidecar: kinds from the column names, SI (the vehicle is unknown)."""
    old = tmp_path / "old.csv"
    old.write_bytes((twist / "t.csv").read_bytes())
    fig = sweep_figure(old, x="payload", color="rotor.twist")
    assert xlabels(fig) == {"payload [kg]"}
    legend = [t.get_text() for t in fig.axes[1].get_legend().get_texts()]
    assert "rotor.twist = 6.5 deg" in legend
    assert fig._suptitle.get_text().startswith("old: ")  # no sweep name: the file's
    fig = sweep_figure(old, x="payload", color="rotor.twist", units="us")
    assert xlabels(fig) == {"payload [lbf]"}
    fig = sweep_figure(old, x="payload", where=["payload==7000 lbf"], kind="rotor1_collective")
    assert "rotor1_collective [deg]" in texts(fig)


def test_old_parquet_without_kinds_and_an_unknown_column(twist, tmp_path):
    t = pq.read_table(twist / "t.parquet")
    fields = [
        pa.field(f.name, f.type, f.nullable, {b"unit": f.metadata[b"unit"]}) for f in t.schema
    ]
    meta = {b"hoverlta.sweep": t.schema.metadata[b"hoverlta.sweep"]}
    old = pa.Table.from_arrays(t.columns, schema=pa.schema(fields, metadata=meta))
    old = old.append_column("custom", pa.array(np.ones(old.num_rows)))
    pq.write_table(old, tmp_path / "old.parquet")
    fig = sweep_figure(tmp_path / "old.parquet", x="payload", kind="custom", color="rotor.twist")
    assert xlabels(fig) == {"payload [lbf]"}  # US from the bundled base vehicle
    assert fig.axes[0].get_ylabel() == "custom [SI]"  # unknown: said so, not a wrong [-]


# --------------------------------------------------------------------------- random x


def test_random_x_is_drawn_as_points_and_median(random_cb):
    fig = sweep_figure(random_cb, x="Z_B", kind="pitch_damping_ratio", where=["payload==8000 lbf"])
    ax = fig.axes[0]
    assert ax.get_xlabel() == "Z_B [ft]"
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "pitch_damping_ratio: median, 10-90 %"
    ]
    assert len(ax.collections) >= 2  # the points and the band, not a zigzag line
