"""Three-view drawings (Fig. 1) and the centers figure (Fig. 2) of hoverlta.plotting.vehicle.

The figures are checked through their artists: the labels, rotor names and
dimension texts are rendered text, the top-view disks are Circle patches at the
rotor hubs, the views are to one scale with equal aspect, and the sides are the
right way round on the page (the front view shows the right side, +y, on the
viewer's left; the top view shows it at the bottom).
"""

from __future__ import annotations

import re
import struct
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Polygon
from matplotlib.text import Text

from hoverlta.analysis.hover import analyze
from hoverlta.drawing.layout import VehicleLayout, vehicle_layout
from hoverlta.model.loader import bundled_text, load_vehicle
from hoverlta.plotting.vehicle.centers import CENTERS_TITLE, centers_figure, write_centers_figure
from hoverlta.plotting.vehicle.dimensions import lateral_spacings
from hoverlta.plotting.vehicle.three_views import layout_figure, write_layout_figure
from published import FT

CONFIGS = ("birotor", "trirotor", "quadrotor")
PAPER_SPACING_FT = {"birotor": 88.0, "trirotor": 70.0, "quadrotor": 85.0}  # Fig. 1 caption
LABELS = ("CG", "CB", "DC lon", "DC lat", "IC lon", "IC lat")
ROOT = Path(__file__).resolve().parents[1]
PROFILE = "[[0,0],[0.05,0.45],[0.2,0.85],[0.4,1.0],[0.7,0.8],[0.95,0.2],[1,0]]"


def _fins_custom_text() -> str:
    """The bundled quadrotor with a custom hull profile and fins instead of a tail added mass."""
    text = bundled_text("quadrotor").replace('name = "quadrotor"', 'name = "fins-custom"')
    text, n = re.subn(r'shape = "spheroid".*\n', f'shape = "custom"\nprofile = {PROFILE}\n', text)
    assert n == 1
    tail = re.search(r"\[tail\]\n(?:.+\n)+", text)
    assert tail is not None
    fins = '[tail]\narm = "136.0 ft"\n\n[tail.fins]\nroot_chord = "40 ft"\n'
    fins += 'tip_chord = "20 ft"\nspan = "25 ft"\n'
    return text.replace(tail.group(0), fins)


@pytest.fixture(scope="module")
def layouts(tmp_path_factory) -> dict[str, VehicleLayout]:
    path = tmp_path_factory.mktemp("veh") / "fins-custom.toml"
    path.write_text(_fins_custom_text())
    out = {n: vehicle_layout(analyze(load_vehicle(n))) for n in CONFIGS}
    out["metric"] = vehicle_layout(analyze(load_vehicle(ROOT / "examples/metric-quadrotor.toml")))
    out["fins"] = vehicle_layout(analyze(load_vehicle(path)))
    return out


def _texts(fig) -> list[str]:
    return [t.get_text() for t in fig.findobj(Text) if t.get_text()]


def _items(fig) -> set[str]:
    """Every comma- or line-separated piece of the figure's texts."""
    return {p.strip() for t in _texts(fig) for p in re.split(r",|\n", t) if p.strip()}


def _view(fig, vehicle: str, view: str):
    (ax,) = [a for a in fig.axes if a.get_gid() == f"{vehicle}:{view}"]
    return ax


def _by_gid(ax, part: str) -> list:
    return [a for a in ax.get_children() if (a.get_gid() or "").find(part) >= 0]


def _png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()[:24]
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def _pixels_per_unit(ax) -> tuple[float, float]:
    (x0, y0), (x1, _), (_, y1) = ax.transData.transform([(0, 0), (1, 0), (0, 1)])
    return abs(x1 - x0), abs(y1 - y0)


@pytest.mark.parametrize("name", CONFIGS)
def test_bundled_three_views(layouts, tmp_path, name) -> None:
    lay = layouts[name]
    (path,) = write_layout_figure(lay, tmp_path / f"{name}.png")
    assert path.stat().st_size > 20_000
    w, h = _png_size(path)
    assert w > 2 * h > 500
    fig = layout_figure(lay)
    items = _items(fig)
    for label in (*LABELS, "tail l_T"):
        assert label in items, label
    texts = _texts(fig)
    for rotor in lay.rotors:
        spin = "ccw" if rotor.spin > 0 else "cw"
        assert any(t.startswith(rotor.name) and f"({spin})" in t for t in texts), rotor.name
    # the lateral spacing of the pairs, from the file, and the paper's value
    (spacing,) = {round(d / FT, 1) for _, _, d in lateral_spacings(lay)}
    assert spacing == PAPER_SPACING_FT[name]
    assert f"{spacing:.1f} ft" in texts
    assert any(t.startswith("hull length 324.0 ft") for t in texts)
    assert "diameter 73.6 ft" in texts
    assert any("Rotor x and z positions are inferred" in t for t in texts)
    assert "lengths in ft" in " ".join(texts)
    top = _view(fig, name, "top")
    circles = [p for p in top.patches if isinstance(p, Circle)]
    assert len(circles) == len(lay.rotors)
    for rotor in lay.rotors:
        (disk,) = _by_gid(top, f":rotor:{rotor.name}")
        assert isinstance(disk, Circle)
        assert np.allclose(disk.center, rotor.center[:2] / FT)
        assert disk.radius == pytest.approx(rotor.radius / FT)
    for view in ("side", "top", "front"):
        assert _view(fig, name, view).get_aspect() == 1.0
    (hull,) = _by_gid(_view(fig, name, "side"), ":hull")
    assert np.ptp(hull.get_xy()[:, 1]) == pytest.approx(73.6)  # max. diameter, to scale
    assert np.ptp(hull.get_xy()[:, 0]) == pytest.approx(324.0)


def test_rotor_x_stations_and_hub_heights(layouts) -> None:
    fig = layout_figure(layouts["trirotor"])
    texts = _texts(fig)
    assert {"63.5 ft fwd", "195.5 ft aft", "8.5 ft", "23.0 ft"} <= set(texts)
    texts = _texts(layout_figure(layouts["birotor"]))
    assert "rotor station x = 0.0 ft (at the CG)" in texts


@pytest.mark.parametrize("name", ["birotor", "quadrotor"])
def test_sides_on_the_page(layouts, name) -> None:
    lay = layouts[name]
    fig = layout_figure(lay)
    fig.canvas.draw()
    front, top = _view(fig, name, "front"), _view(fig, name, "top")
    pages = {}
    for rotor in lay.rotors:
        (line,) = [a for a in _by_gid(front, f":rotor:{rotor.name}") if isinstance(a, Line2D)]
        xy = front.transData.transform(np.column_stack(line.get_data()))
        (disk,) = _by_gid(top, f":rotor:{rotor.name}")
        pages[rotor.name] = (xy[:, 0].mean(), top.transData.transform(disk.center)[1])
    leftmost = min(lay.rotors, key=lambda r: pages[r.name][0])
    assert leftmost.center[1] > 0  # front view: the right side on the viewer's left
    lowest = min(lay.rotors, key=lambda r: pages[r.name][1])
    assert lowest.center[1] > 0  # top view: the right side at the bottom of the page
    if name == "birotor":
        assert pages["right"][0] < pages["left"][0] and pages["right"][1] < pages["left"][1]


def test_spin_arrows_turn_the_right_way(layouts) -> None:
    lay = layouts["quadrotor"]
    fig = layout_figure(lay)
    top = _view(fig, "quadrotor", "top")
    for rotor in lay.rotors:
        (arc,) = _by_gid(top, f":spin:{rotor.name}:")
        xy = top.transData.transform(np.column_stack(arc.get_data()))
        d = xy - top.transData.transform(rotor.center[:2] / FT)
        turn = np.sum(d[:-1, 0] * d[1:, 1] - d[:-1, 1] * d[1:, 0])  # > 0: ccw on the page
        assert np.sign(turn) == rotor.spin, rotor.name  # the page shows the view from above


def test_three_vehicles_one_scale(layouts, tmp_path) -> None:
    lays = [layouts[n] for n in CONFIGS]
    fig = layout_figure(lays, title="Fig. 1 Configuration geometry")
    views = [_view(fig, n, v) for n in CONFIGS for v in ("side", "top", "front")]
    scales = np.array([_pixels_per_unit(ax) for ax in views])
    assert np.allclose(scales, scales[0, 0], rtol=1e-9)  # equal aspect, one scale
    assert "Fig. 1 Configuration geometry" in _texts(fig)
    texts = _texts(fig)
    for n in CONFIGS:
        assert f"{PAPER_SPACING_FT[n]:.1f} ft" in texts
    # the inferred-rotor note is printed once for the three
    assert sum("inferred" in t for t in texts) == 1
    paths = write_layout_figure(lays, tmp_path / "fig1", formats=["png", "svg"])
    assert [p.suffix for p in paths] == [".png", ".svg"]
    assert all(p.stat().st_size > 20_000 for p in paths)
    assert "</svg>" in paths[1].read_text()


def test_metric_vehicle_in_si(layouts, tmp_path) -> None:
    lay = layouts["metric"]
    fig = layout_figure(lay)
    texts = _texts(fig)
    (d,) = {round(d, 1) for _, _, d in lateral_spacings(lay)}
    assert f"{d:.1f} m" in texts and d == 40.0
    assert any(t.startswith("hull length 120.0 m") for t in texts)
    assert "x [m]  (forward \u2192)" in texts
    assert not [t for t in texts if re.search(r"\d ft\b|\[ft\]", t)]
    assert not any("inferred" in t for t in texts)
    top = _view(fig, "metric-quadrotor", "top")
    assert len([p for p in top.patches if isinstance(p, Circle)]) == 4
    # US units on request: the same drawing in ft
    texts_us = _texts(layout_figure(lay, units="us"))
    assert f"{40.0 / FT:.1f} ft" in texts_us
    (path,) = write_layout_figure(lay, tmp_path / "metric.svg")
    assert path.stat().st_size > 20_000


def test_fins_and_custom_profile(layouts, tmp_path) -> None:
    lay = layouts["fins"]
    assert lay.hull.description == "the file's profile" and len(lay.fins) == 4
    fig = layout_figure(lay)
    (path,) = write_layout_figure(lay, tmp_path / "fins.png")
    assert path.stat().st_size > 20_000
    side, top, front = (_view(fig, "fins-custom", v) for v in ("side", "top", "front"))
    for ax in (side, top):  # two fins flat, two edge-on
        flat = [a for a in _by_gid(ax, ":fin:") if isinstance(a, Polygon)]
        edge = [a for a in _by_gid(ax, ":fin-edge:") if isinstance(a, Line2D)]
        assert len(flat) == 2 and len(edge) == 2
    assert len(_by_gid(front, ":fin-edge:")) == 4  # all edge-on seen from ahead
    # the upper fin in the side view spans the root and tip chords at its height
    fin = next(f for f in lay.fins if f.direction == (0.0, -1.0))
    (upper,) = [
        p
        for p in _by_gid(side, ":fin:")
        if isinstance(p, Polygon) and p.get_xy()[:, 1].mean() > -lay.hull.axis_z / FT
    ]
    xy = upper.get_xy()
    assert np.ptp(xy[:, 0]) == pytest.approx(fin.root_chord / FT)
    assert xy[:, 1].max() == pytest.approx((-lay.hull.axis_z + fin.root_radius + fin.span) / FT)
    # the hull is the file's profile: nose and tail where the layout puts them
    (hull,) = _by_gid(side, ":hull")
    assert hull.get_xy()[:, 0].max() == pytest.approx(lay.hull.x[0] / FT)
    assert hull.get_xy()[:, 0].min() == pytest.approx(lay.hull.x[-1] / FT)
    assert "Hull: the file's profile." in " ".join(_texts(fig))
    assert "fin" in " ".join(_texts(fig))  # the legend entry


@pytest.mark.parametrize("name", ["birotor", "metric"])
def test_centers_figure(layouts, tmp_path, name) -> None:
    lay = layouts[name]
    fig = centers_figure(lay)
    texts = _texts(fig)
    assert any(t.startswith(CENTERS_TITLE) for t in texts)
    unit, f = ("ft", 1 / FT) if name == "birotor" else ("m", 1.0)
    items = _items(fig)
    for label in LABELS:
        assert label in items, label
    for p in lay.points:
        if p.key in ("CG", "tail"):
            continue
        height = -p.position[2] * f
        assert f"{height:.1f} {unit}" in texts, p.key  # its height dimension
    x_dc = lay.point("DC_longitudinal").position[0] * f
    assert f"{abs(x_dc):.1f} {unit} aft" in texts
    vehicle = lay.vehicle.name
    for view in ("centers-side", "centers-front"):
        assert _view(fig, vehicle, view).get_aspect() == 1.0
    paths = write_centers_figure(lay, tmp_path / "fig2", formats=["png", "svg"])
    assert [p.suffix for p in paths] == [".png", ".svg"] and all(
        p.stat().st_size > 10_000 for p in paths
    )


def test_bad_arguments(layouts, tmp_path) -> None:
    with pytest.raises(ValueError, match="units"):
        layout_figure(layouts["birotor"], units="imperial")
    with pytest.raises(ValueError, match="no vehicle"):
        layout_figure([])
    with pytest.raises(ValueError, match=r"\.png or \.svg"):
        write_layout_figure(layouts["birotor"], tmp_path / "fig.jpg")


def test_layout_without_lateral_instant_center(layouts) -> None:
    lay = layouts["birotor"]
    no_ic = replace(lay, points=tuple(p for p in lay.points if p.key != "IC_lateral"))
    fig = layout_figure(no_ic)
    items = _items(fig)
    assert "IC lon" in items and "IC lat" not in items
    assert not any(t.startswith("IC lat") for t in _texts(fig))  # nor in the legend
    assert "IC lat" not in _items(centers_figure(no_ic))


HOSTILE_TEXT = ["$x^", "$\\alpha$", "[/]", "<script>alert(1)</script>", "a_b^c", "C:\\x\\",
                "50 % $", "\\$", "{}", "名前", "$$", "\\frac{1}{0}"]  # fmt: skip


@pytest.mark.parametrize("text", HOSTILE_TEXT)
def test_plain_text_is_drawn_literally(text) -> None:
    """plain_text(s) is never mathtext and matplotlib shows exactly s, alone or next to
    hoverlta's own $...$ (which still parses)."""
    from matplotlib.cbook import is_math_text
    from matplotlib.mathtext import MathTextParser

    from hoverlta.plotting.style import plain_text

    shown = plain_text(text)
    assert not is_math_text(shown)
    assert Text(0, 0, shown)._preprocess_math(shown) == (text + " " * text.endswith("\\"), False)
    mixed = f"{shown}: $\\theta$"
    assert is_math_text(mixed)
    MathTextParser("path").parse(mixed)  # no parse error from the user's part


def test_user_text_in_drawings_is_literal(tmp_path) -> None:
    """A vehicle whose name, description and notes are markup, mathtext and HTML: every
    text of its drawings is literal (no mathtext at all: these figures use none), and
    the PNG and SVG are written (the SVG well-formed)."""
    import xml.etree.ElementTree as ET

    from matplotlib.cbook import is_math_text

    from hoverlta.drawing.mode_shapes import mode_shapes
    from hoverlta.plotting.mode_shapes import mode_shape_figure

    name = "$\\alpha$ [/] <b>x</b> $x^"
    text = bundled_text("quadrotor").replace('name = "quadrotor"', f"name = '{name}'")
    text = text.replace("description = ", "description = '$\\frac{1}{0}$' # ", 1)
    text = text.replace("notes = [", "notes = ['cost $5 and $6', '$\\theta$', ", 1)
    path = tmp_path / "hostile.toml"
    path.write_text(text, encoding="utf-8")
    analysis = analyze(load_vehicle(path))
    lay = vehicle_layout(analysis)
    assert lay.vehicle.name == name and "$\\theta$" in lay.notes
    figures = {"views": layout_figure(lay), "centers": centers_figure(lay),
               "modes": mode_shape_figure(mode_shapes(analysis, layout=lay))}  # fmt: skip
    for what, fig in figures.items():
        texts = _texts(fig)
        assert any("\\$\\alpha\\$" in t for t in texts), what  # the name, escaped
        assert not [t for t in texts if is_math_text(t)], what
    assert any("\\$\\theta\\$" in t for t in _texts(figures["views"]))  # a note, escaped
    for p in write_layout_figure(lay, tmp_path / "views", formats=["png", "svg"]):
        assert p.stat().st_size > 10_000
    ET.parse(tmp_path / "views.svg")


def test_centers_figure_with_the_cb_at_the_cg(tmp_path) -> None:
    """Z_B = 0: every point at one height. The zoom stays finite (the instant center is
    undefined and said so in a note, not put at infinity)."""
    text = re.sub(r'^Z_B = .*$', 'Z_B = "0 ft"', bundled_text("birotor"), flags=re.M)
    path = tmp_path / "zb0.toml"
    path.write_text(text)
    lay = vehicle_layout(analyze(load_vehicle(path)))
    assert lay.point("IC_longitudinal") is None
    assert any(n.startswith("Pitch instant center undefined") and "the CB is at the CG" in n
               for n in lay.notes)  # fmt: skip
    png = write_centers_figure(lay, tmp_path / "c.png")[0]
    width, height = _png_size(png)
    assert 1000 < width < 4000 and 600 < height < 2000
    assert any("Pitch instant center undefined" in t for t in _texts(centers_figure(lay)))
