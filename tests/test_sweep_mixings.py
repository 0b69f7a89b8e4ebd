"""Vehicle-file mixings in sweeps: columns equal to ``analyze`` of each variant."""

import math

import numpy as np
import pytest

from hoverlta.analysis.batch import vehicle_arrays
from hoverlta.analysis.hover import analyze
from hoverlta.core.linear_model import ACCELERATIONS
from hoverlta.model.loader import bundled_text, load_vehicle
from hoverlta.sweeps.columns import user_mixing_column
from hoverlta.sweeps.engine import evaluate_sweep
from hoverlta.sweeps.parse import read_sweep_text
from hoverlta.sweeps.variants import chunk_table, columns, variant_vehicle
from test_sweep_engine import RTOL  # the sweep-equals-analyze criterion, defined once

MIXINGS = """

[[mixings]]
name = "pitch"
description = "Differential longitudinal collective: nose-up pitch."
collective = { front_left = 1.0, front_right = 1.0, rear_left = -1.0, rear_right = -1.0 }

[[mixings]]
name = "yaw"
description = "Opposite fore-aft cyclic on the left and right rotors."
longitudinal_cyclic = { front_left = 1.0, rear_left = 1.0, front_right = -1.0, rear_right = -1.0 }
"""

SPEC = """
[sweep]
name = "mixings"

[[parameters]]
name = "vehicle"
values = ["quadrotor", "{path}"]

[[parameters]]
name = "payload"
values = ["500 kg", "3000 kg"]

[[parameters]]
name = "rotor.z"
values = ["2 m", "4 m"]

[[parameters]]
name = "rotor.x_shift"
values = ["-3 m", "0 m", "5 m"]
"""


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    path = tmp_path_factory.mktemp("mix") / "quad-mixings.toml"
    path.write_text(bundled_text("quadrotor").replace('name = "quadrotor"', 'name = "quad-mix"')
                    + MIXINGS)  # fmt: skip
    spec = read_sweep_text(SPEC.format(path=path), "mixings.toml")
    return spec, chunk_table(spec, 0).to_pydict()


def test_the_columns_are_the_union_of_the_bases_mixings(sweep):
    spec, _ = sweep
    names = [c.name for c in columns(spec)]
    for mixing in ("pitch", "yaw"):
        for acc in ACCELERATIONS:
            assert user_mixing_column(mixing, acc) in names
    assert len([n for n in names if n.startswith("mixing.")]) == 2 * 6


def test_every_variant_equals_analyze(sweep):
    spec, t = sweep
    checked = 0
    for i in range(spec.size):
        v = variant_vehicle(spec, i)
        if not t["feasible"][i]:
            continue
        mine = analyze(v).control_sensitivity()
        for mixing in ("pitch", "yaw"):
            cols = [t[user_mixing_column(mixing, acc)][i] for acc in ACCELERATIONS]
            if mixing not in [m.name for m in v.mixings]:
                assert cols == [None] * 6, (i, mixing)
                continue
            ref = mine[mixing]
            scale = max(abs(x) for x in ref.values())
            assert scale > 0
            for acc, got in zip(ACCELERATIONS, cols, strict=True):
                assert got == pytest.approx(ref[acc], rel=RTOL, abs=RTOL * scale), (i, acc)
            checked += 1
    assert checked == 2 * 2 * 2 * 3  # both mixings of every variant of the second base


def test_the_mixings_respond_as_designed(sweep):
    """Mirror symmetry: front-rear differential collective pitches without rolling;
    opposite left-right cyclic yaws without surge or heave."""
    spec, t = sweep

    def col(m, acc, i):
        return t[user_mixing_column(m, acc)][i]

    n = 0
    for i in range(spec.size):
        if col("pitch", "q_dot", i) is None:
            continue
        n += 1
        assert col("pitch", "q_dot", i) > 0
        assert col("pitch", "p_dot", i) == 0.0 and col("pitch", "v_dot", i) == 0.0
        assert abs(col("yaw", "r_dot", i)) > 0
        assert col("yaw", "u_dot", i) == 0.0 and col("yaw", "w_dot", i) == 0.0
    assert n == 12


def test_evaluate_sweep_checks_the_weights_shape():
    a = vehicle_arrays([load_vehicle("quadrotor")])
    with pytest.raises(ValueError, match=r"shape \(4, 3\)"):
        evaluate_sweep(a, mixings={"m": np.ones((3, 3))})
    res = evaluate_sweep(a, mixings={"m": np.zeros((4, 3))})
    assert all(res.columns[user_mixing_column("m", acc)][0] == 0.0 for acc in ACCELERATIONS)
    # a 1-deg weight on one rotor's collective gives that rotor's B column
    w = np.zeros((4, 3))
    w[0, 0] = 1.0
    res = evaluate_sweep(a, mixings={"one": w})
    an = analyze(load_vehicle("quadrotor"))
    _, b = an.state_space("longitudinal")
    w_dot = res.columns[user_mixing_column("one", "w_dot")][0]
    assert w_dot == pytest.approx(b[1, 0], rel=1e-9)  # row w_DC, input rotor 1 collective
    assert not math.isnan(w_dot)


def test_the_control_picture_shows_the_files_mixings(tmp_path):
    from typer.testing import CliRunner

    from hoverlta.cli.main import app
    from hoverlta.plotting.sweep.control import CONTROL_PANELS, control_panels
    from hoverlta.sweeps.results import SweepResults

    (tmp_path / "q.toml").write_text(bundled_text("quadrotor") + MIXINGS)
    spec = '[sweep]\nname = "m"\nbase = "q.toml"\n\n[[parameters]]\nname = "payload"\n'
    (tmp_path / "s.toml").write_text(spec + 'values = ["2000 lbf", "8000 lbf"]\n')
    run = CliRunner()
    r = run.invoke(app, ["sweep", str(tmp_path / "s.toml"), "--out", str(tmp_path / "r.parquet")])
    assert r.exit_code == 0, r.output
    panels = control_panels(SweepResults(tmp_path / "r.parquet"))
    assert [c for c, _ in panels] == [c for c, _ in CONTROL_PANELS[:-1]] + [
        "mixing.pitch.q_dot", "mixing.yaw.r_dot", "thrust_margin"]  # fmt: skip
    r = run.invoke(app, ["sweep-plot", str(tmp_path / "r.parquet"), "--x", "payload",
                         "--kind", "control", "--out", str(tmp_path / "c.png")])  # fmt: skip
    assert r.exit_code == 0, r.output
    assert (tmp_path / "c.png").stat().st_size > 20_000
