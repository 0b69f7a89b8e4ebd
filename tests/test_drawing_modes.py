"""Mode-shape drawings (hoverlta.plotting.mode_shapes): strips, IC, rotation, table, files."""

from __future__ import annotations

import dataclasses
import math
import re
import struct
from pathlib import Path

import numpy as np
import pytest
from matplotlib.text import Text

from hoverlta.analysis.hover import analyze
from hoverlta.drawing.mode_shapes import mode_shapes
from hoverlta.model.loader import bundled_text, load_vehicle, read_vehicle_text
from hoverlta.plotting.mode_shapes import mode_shape_figure, write_mode_shape_figure
from published import FT

ROOT = Path(__file__).resolve().parents[1]
VEHICLES = ("birotor", "trirotor", "quadrotor", "metric")
STATES = {"longitudinal": ("u_DC", "w_DC", "q", "theta"), "lateral": ("v_DC", "p", "r", "phi")}


def _load(name: str):
    if name == "metric":
        return load_vehicle(ROOT / "examples" / "metric-quadrotor.toml")
    return load_vehicle(name)


@pytest.fixture(scope="module")
def analyses():
    return {n: analyze(_load(n)) for n in VEHICLES}


@pytest.fixture(scope="module")
def figures(analyses):
    out = {}
    for n, a in analyses.items():
        shapes = mode_shapes(a)
        out[n] = (shapes, mode_shape_figure(shapes))
    return out


def _texts(fig) -> list[str]:
    """Every text of the figure, the table cells' included."""
    out = [t.get_text() for t in fig.findobj(Text)]
    for ax in fig.axes:
        for tab in ax.tables:
            out += [c.get_text().get_text() for c in tab.get_celld().values()]
    return out


def _axes(fig, prefix: str) -> list:
    return [ax for ax in fig.axes if (ax.get_gid() or "").startswith(prefix)]


def _line(ax, gid: str) -> np.ndarray:
    lines = [ln for ln in ax.get_lines() if ln.get_gid() == gid]
    assert len(lines) == 1, (gid, len(lines))
    return np.asarray(lines[0].get_xydata(), dtype=float)


def _lines(ax, gid: str) -> list[np.ndarray]:
    return [np.asarray(ln.get_xydata(), dtype=float) for ln in ax.get_lines()
            if ln.get_gid() == gid]  # fmt: skip


def _projection(point, view: str, factor: float) -> np.ndarray:
    """Independent of the module: side (x, -z), front (y, -z) on an inverted axis."""
    x, y, z = np.asarray(point, dtype=float) * factor
    return {"side": np.array([x, -z]), "front": np.array([y, -z]), "top": np.array([x, y])}[view]


def _angle(seg: np.ndarray) -> float:
    d = seg[1] - seg[0]
    return math.atan2(d[1], d[0])


def _wrap(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def _png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()[:24]
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


# ---------------------------------------------------------------------- figures


def test_bundled_vehicles_have_a_pitch_and_a_roll_sway_mode(figures) -> None:
    for name, (shapes, _) in figures.items():
        assert [(s.axis, s.view) for s in shapes] == [("longitudinal", "side"),
                                                      ("lateral", "front")], name  # fmt: skip


@pytest.mark.parametrize("name", VEHICLES)
def test_one_strip_row_per_mode_with_a_panel_per_snapshot(figures, name) -> None:
    shapes, fig = figures[name]
    for i, s in enumerate(shapes):
        strip = _axes(fig, f"snapshot-{i}-")
        assert len(strip) == len(s.times) == 5
        assert len(_axes(fig, f"overlay-{i}")) == 1
        assert len(_axes(fig, f"table-{i}")) == 1
        # one strip: same row, same limits, equal aspect
        assert len({round(ax.get_position().y0, 6) for ax in strip}) == 1
        assert len({(ax.get_xlim(), ax.get_ylim()) for ax in strip}) == 1
        assert all(ax.get_aspect() == 1.0 for ax in strip)
    assert not _axes(fig, f"snapshot-{len(shapes)}-")


@pytest.mark.parametrize("n", [3, 5])
def test_snapshot_count_and_time_titles(analyses, n) -> None:
    shapes = mode_shapes(analyses["trirotor"], snapshots=n)
    fig = mode_shape_figure(shapes)
    for i, s in enumerate(shapes):
        strip = sorted(_axes(fig, f"snapshot-{i}-"), key=lambda ax: ax.get_position().x0)
        assert len(strip) == n
        titles = [ax.get_title().split("\n")[0] for ax in strip]
        assert titles[0] == "t = 0"
        assert titles[-1] == f"t = T = {s.period:.1f} s"
        if n == 3:
            assert titles[1] == f"t = T/2 = {s.period / 2:.1f} s"
        else:
            assert titles[1] == f"t = T/4 = {s.period / 4:.1f} s"
            assert titles[3] == f"t = 3T/4 = {3 * s.period / 4:.1f} s"


@pytest.mark.parametrize("name", VEHICLES)
def test_texts_carry_names_period_amplitude_ic_states_and_units(figures, name) -> None:
    shapes, fig = figures[name]
    texts = _texts(fig)
    joined = "\n".join(texts)
    us = shapes[0].layout.vehicle.display_units == "us"
    assert (name == "metric") != us  # the example is SI, the paper's vehicles ft
    for s in shapes:
        assert s.name in joined
        assert f"T = {s.period:.1f} s" in joined
        assert f"zeta = {s.damping_ratio:.3g}" in joined
        assert "reference angle" in joined and "10 deg at t = 0" in joined
        assert "decay per period" in joined and "included" in joined
        for state in STATES[s.axis]:
            assert state in texts, state  # a table cell of its own
    assert texts.count("IC") >= 2 * 5  # a label in every snapshot panel
    cells = set(texts)
    for unit in (("ft/s", "ft") if us else ("m/s", "m")) + ("deg/s", "deg"):
        assert unit in cells, unit
    assert re.search(r"\[ft\]" if us else r"\[m\]", joined)


def test_table_values_in_display_units(figures) -> None:
    shapes, fig = figures["birotor"]
    tab = _axes(fig, "table-0")[0].tables[0]
    rows = {}
    for (r, c), cell in tab.get_celld().items():
        rows.setdefault(r, {})[c] = cell.get_text().get_text()
    by_state = {v[0]: v for r, v in rows.items() if r > 0}
    u = next(row for row in shapes[0].rows if row.name == "u_DC")
    assert float(by_state["u_DC"][2]) == pytest.approx(u.amplitude / FT, rel=2e-3)
    assert by_state["u_DC"][3] == "ft/s"
    assert float(by_state["u_DC"][4]) == pytest.approx(math.degrees(u.phase), abs=0.06)
    assert by_state["theta"][2] == "10" and by_state["theta"][3] == "deg"
    assert float(by_state["theta"][4]) == 0.0
    assert by_state["x"][3] == "ft"
    names = [rows[r][0] for r in sorted(rows) if r > 0]
    assert names == ["u_DC", "w_DC", "q", "theta", "x", "z"]  # theta not twice


def test_si_units_on_request(analyses) -> None:
    shapes = mode_shapes(analyses["birotor"])
    fig = mode_shape_figure(shapes, units="si")
    texts = _texts(fig)
    assert "m/s" in texts and "ft/s" not in texts
    ic = _line(_axes(fig, "snapshot-0-0")[0], "ic")[0]
    assert ic == pytest.approx(_projection(shapes[0].instant_center, "side", 1.0))


# --------------------------------------------------------------- geometry drawn


@pytest.mark.parametrize("name", VEHICLES)
def test_ic_marker_fixed_at_the_projected_instant_center(figures, name) -> None:
    shapes, fig = figures[name]
    factor = 1.0 / FT if shapes[0].layout.vehicle.display_units == "us" else 1.0
    for i, s in enumerate(shapes):
        expected = _projection(s.instant_center, s.view, factor)
        for ax in _axes(fig, f"snapshot-{i}-") + _axes(fig, f"overlay-{i}"):
            marker = _line(ax, "ic")
            assert marker.shape == (1, 2)
            assert marker[0] == pytest.approx(expected, abs=1e-9)
            if s.view == "front":
                assert ax.xaxis_inverted()  # looking aft: +y on the viewer's left


@pytest.mark.parametrize("name", VEHICLES)
def test_dc_moves_with_the_hull(figures, name) -> None:
    shapes, fig = figures[name]
    factor = 1.0 / FT if shapes[0].layout.vehicle.display_units == "us" else 1.0
    for i, s in enumerate(shapes):
        seen = []
        for k in range(len(s.times)):
            ax = _axes(fig, f"snapshot-{i}-{k}")[0]
            dc = _line(ax, "dc")[0]
            assert dc == pytest.approx(_projection(s.moved(s.pivot, k), s.view, factor))
            seen.append(dc)
        assert np.ptp(np.array(seen)[:, 0]) > 0.05 * factor  # it does move


@pytest.mark.parametrize("name", VEHICLES)
def test_side_view_hull_rotated_by_the_reference_amplitude(figures, name) -> None:
    shapes, fig = figures[name]
    s = shapes[0]
    assert s.view == "side" and s.reference == "theta"
    n = len(s.layout.hull.x)
    for k in range(len(s.times)):
        ax = _axes(fig, f"snapshot-0-{k}")[0]
        trim, hull = _line(ax, "trim-hull"), _line(ax, "hull")
        tail_to_nose = lambda p: _angle(np.array([p[n - 1], p[0]]))  # noqa: E731
        turn = _wrap(tail_to_nose(hull) - tail_to_nose(trim))
        assert turn == pytest.approx(s.motion.attitude[k][1], abs=1e-9)
        if k == 0:
            assert turn == pytest.approx(math.radians(10.0), abs=1e-9)  # nose up 10 deg
    # the hull pivots about the IC high above, not about its middle: at t = 0 (nose up) the DC
    # has swung forward by the IC's height times the angle, like a pendulum's bob
    factor = 1.0 / FT if name != "metric" else 1.0
    at0 = _line(_axes(fig, "snapshot-0-0")[0], "dc")[0]
    trim_dc = _projection(s.pivot, "side", factor)
    height = (s.pivot[2] - s.instant_center[2]) * factor
    assert height > 15.0 * factor
    assert at0[0] - trim_dc[0] == pytest.approx(height * s.amplitude, rel=1e-3)


@pytest.mark.parametrize("name", VEHICLES)
def test_front_view_rotors_rolled_by_the_reference_amplitude(figures, name) -> None:
    shapes, fig = figures[name]
    s = shapes[1]
    assert s.view == "front" and s.reference == "phi"
    for k in (0, 2):
        ax = _axes(fig, f"snapshot-1-{k}")[0]
        trim, moved = _lines(ax, "trim-rotor"), _lines(ax, "rotor")
        assert len(trim) == len(moved) >= 2
        phi = s.motion.attitude[k][0]
        for a, b in zip(trim, moved, strict=True):
            # data (y, -z): a roll phi turns the data by -phi (drawn mirrored: +phi)
            assert _wrap(_angle(b) - _angle(a)) == pytest.approx(-phi, abs=1e-3)
        if k == 0:
            assert abs(phi) == pytest.approx(math.radians(10.0), abs=1e-9)


def test_overlay_has_every_snapshot_and_the_paths(figures) -> None:
    shapes, fig = figures["trirotor"]
    for i, s in enumerate(shapes):
        ax = _axes(fig, f"overlay-{i}")[0]
        assert len(_lines(ax, "overlay-hull")) == len(s.times)
        assert len(_lines(ax, "dc")) == len(s.times)
        dc_path = _line(ax, "dc-path")
        f = 1.0 / FT
        assert dc_path[0] == pytest.approx(_projection(s.moved(s.pivot, 0), s.view, f))
        assert dc_path[-1] == pytest.approx(_projection(s.moved(s.pivot, -1), s.view, f))
        assert len(_lines(ax, "path")) >= 4


def test_hidden_rotor_is_dotted(figures) -> None:
    shapes, fig = figures["trirotor"]  # the tail rotor is behind the hull looking aft
    ax = _axes(fig, "snapshot-1-0")[0]
    hidden = [ln for ln in ax.get_lines() if ln.get_gid() == "hidden-rotor"]
    assert len(hidden) == 1 and hidden[0].get_linestyle() == ":"
    assert "behind the hull (tail rotor)" in "\n".join(_texts(fig))


def test_custom_profile_and_undamped_shape(tmp_path) -> None:
    text = re.sub(r'^shape = "spheroid".*$',
                  'shape = "custom"\nprofile = [[0, 0.1], [0.3, 1.0], [0.8, 0.7], [1, 0.2]]',
                  bundled_text("quadrotor"), flags=re.M)  # fmt: skip
    shapes = mode_shapes(analyze(read_vehicle_text(text)), decay=False)
    fig = mode_shape_figure(shapes, title="custom hull")
    joined = "\n".join(_texts(fig))
    assert "custom hull" in joined and "not included (undamped shape)" in joined
    hull = _line(_axes(fig, "snapshot-0-0")[0], "hull")
    assert len(hull) == 2 * 4 + 1  # the profile's stations, closed


def test_without_instant_center_and_in_top_view(figures) -> None:
    shapes, _ = figures["quadrotor"]
    lat = dataclasses.replace(shapes[1], instant_center=None, view="top")
    fig = mode_shape_figure([lat])
    strip = _axes(fig, "snapshot-0-")
    assert len(strip) == 5 and all(ax.yaxis_inverted() for ax in strip)  # right side down
    assert not [ln for ax in fig.axes for ln in ax.get_lines() if ln.get_gid() == "ic"]
    assert "no instant center" in "\n".join(_texts(fig))
    rotor = _lines(strip[0], "trim-rotor")[0]
    assert len(rotor) > 10  # a disk seen from above is a circle


# ------------------------------------------------------------------------ files


def test_png_and_svg_written(analyses, tmp_path) -> None:
    shapes = mode_shapes(analyses["quadrotor"])
    paths = write_mode_shape_figure(shapes, tmp_path / "modes", formats=["png", "svg"])
    assert [p.suffix for p in paths] == [".png", ".svg"]
    assert paths[0].stat().st_size > 50_000
    w, h = _png_size(paths[0])
    assert 1200 <= w <= 4000 and 1200 <= h <= 4000, (w, h)
    svg = paths[1].read_text()
    assert "</svg>" in svg and len(svg) > 50_000
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]
    (one,) = write_mode_shape_figure(shapes[:1], tmp_path / "pitch.png", units="si")
    assert one.stat().st_size > 20_000 and _png_size(one)[1] < h


def test_errors(analyses, tmp_path) -> None:
    with pytest.raises(ValueError, match="no mode shape"):
        mode_shape_figure([])
    with pytest.raises(ValueError, match="no mode shape"):
        write_mode_shape_figure([], tmp_path / "x.png")
    shapes = mode_shapes(analyses["birotor"])
    with pytest.raises(ValueError, match="units"):
        mode_shape_figure(shapes, units="imperial")
    with pytest.raises(ValueError, match="png or .svg"):
        write_mode_shape_figure(shapes, tmp_path / "x.pdf")
