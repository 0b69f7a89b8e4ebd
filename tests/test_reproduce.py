"""``hoverlta reproduce``: the comparison rows, the report directory, the command."""

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from hoverlta.analysis.hover import analyze
from hoverlta.cli.main import app
from hoverlta.model.loader import load_vehicle
from hoverlta.paper.reproduction import Context, compare_with_paper, published_values
from hoverlta.report import build as build_mod
from hoverlta.report.parallel import FigureSpec
from published import DATA, DEG, FT, LBF


@pytest.fixture(scope="module")
def rep():
    return compare_with_paper(Context())


def test_package_copy_of_published_values_is_the_reference():
    ours = (DATA / "published-values.csv").read_text()
    from importlib import resources

    theirs = resources.files("hoverlta.paper").joinpath("data/published-values.csv").read_text()
    assert ours == theirs
    assert len(published_values()) == len(ours.strip().splitlines()) - 1


def test_every_published_value_has_a_row(rep):
    assert [c.id for c in rep.comparisons] == list(published_values())


def test_rows_agree_with_the_analysis_api(rep):
    by = {c.id: c for c in rep.comparisons}
    tri = analyze(
        load_vehicle("trirotor").with_options(rotor_model="uniform", dc_convention="paper")
    )
    s = tri.control_sensitivity()
    assert by["t2_col_wdot_tri"].hoverlta == pytest.approx(
        s["collective"]["w_dot"] / FT * DEG, rel=1e-12
    )
    assert by["t2_dlc_qdot_tri"].hoverlta == pytest.approx(
        s["differential_longitudinal_collective"]["q_dot"], rel=1e-12
    )
    bi = analyze(load_vehicle("birotor"))
    pitch = next(m.mode for m in bi.modes if m.mode.name == "pitch oscillation")
    assert by["txt_long_period"].hoverlta == pytest.approx(pitch.period, rel=1e-12)
    assert by["t1_untrimmed_quad"].hoverlta == pytest.approx(
        analyze(load_vehicle("quadrotor")).max_thrust()["untrimmed"] / LBF, rel=1e-12
    )


def test_status_follows_printed_precision(rep):
    for c in rep.comparisons:
        if c.status in ("agrees", "differs") and c.id != "txt_long_damping":
            within = abs(c.hoverlta - c.paper) <= c.tolerance * (1 + 1e-9)
            assert (c.status == "agrees") == within, c.id
        if c.status == "differs":
            assert c.reason, f"{c.id} differs without a reason"


def test_known_agreements_and_deviations(rep):
    by = {c.id: c.status for c in rep.comparisons}
    for id_ in (
        "t2_col_wdot_bi",
        "t2_col_qdot_bi",
        "txt_long_damping_tri",
        "txt_climb_rate",
        "txt_ZICstar",
        "txt_yaw_90",
        "t2_dcyc_rdot_tri",
    ):
        assert by[id_] == "agrees", id_
    for id_ in (
        "txt_heave_tau_quad",
        "txt_heave_tau_bi",
        "t2_latc_pdot_quad",
        "txt_yaw_accel",
        "t1_trimmed_tri",
    ):
        assert by[id_] == "differs", id_


def test_report_is_written_and_self_contained(tmp_path):
    out = tmp_path / "report"
    result = build_mod.build_report(out)
    html = (out / "index.html").read_text()
    assert "Table 2" in html and "Every published value" in html
    assert "t2_col_wdot_bi" in html
    assert "<h2>Nonlinear simulation</h2>" in html
    assert html.count("Dashed: the same steps flown in the nonlinear 6-DOF") == 8  # alt+caption
    for name in ("fig6.png", "fig9.png", "nonlinear_lateral_cyclic_10deg.png",
                 "nonlinear_gust_6_5knot.png", "nonlinear_rotor_failure.png"):
        assert name in result.figures
    data = json.loads((out / "comparison.json").read_text())
    assert len(data["comparisons"]) == len(published_values())
    for name in result.figures:
        assert (out / "figures" / name).stat().st_size > 1000
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".report.")]


def test_failed_run_leaves_the_old_report(tmp_path, monkeypatch):
    out = tmp_path / "report"
    out.mkdir()
    (out / "index.html").write_text("old")
    (out / ".hoverlta-report").write_text('{"written_by": "hoverlta", "files": ["index.html"]}')

    def boom(ctx, stem):
        raise RuntimeError("figure failed")

    monkeypatch.setattr(build_mod, "FIGURES", [FigureSpec("x", "x", "x", "rotor", boom)])
    with pytest.raises(RuntimeError):
        build_mod.build_report(out)
    assert (out / "index.html").read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report"]


def test_cli_reproduce_json(tmp_path):
    result = CliRunner().invoke(app, ["reproduce", "--out", str(tmp_path / "r"), "-f", "json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["counts"]["agrees"] > 40
    assert Path(data["report"]).exists()
    assert {"fig6.png", "fig7.png", "fig8.png", "fig9.png", "nonlinear_rotor_failure.png"} <= set(
        data["figures"])


def test_figures_drawn_in_worker_processes_match_the_serial_run(tmp_path, monkeypatch):
    import os

    def fake(ctx, stem):
        png, svg = stem.with_suffix(".png"), stem.with_suffix(".svg")
        png.write_text(f"{stem.name} {os.getpid()}")
        svg.write_text(stem.name)
        return png, svg

    specs = [FigureSpec(f"f{k}", f"F{k}", "c", "rotor", fake) for k in range(4)]
    monkeypatch.setattr(build_mod, "FIGURES", specs)
    steps = []
    for workers in (1, 2):
        d = tmp_path / f"w{workers}"
        d.mkdir()
        drawn = build_mod._draw_figures(Context(), d, workers, lambda t, k: steps.append(t))
        assert [p.name for p, _ in drawn] == [f"f{k}.png" for k in range(4)]  # spec order
        pids = {p.read_text().split()[1] for p, _ in drawn}
        if workers == 1:
            assert pids == {str(os.getpid())}
        else:
            assert str(os.getpid()) not in pids  # drawn in forked workers
    assert len(steps) == 8
