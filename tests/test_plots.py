"""The figures (hoverlta.plotting): Figs. 4-9 are written, non-empty and of sane size."""

from __future__ import annotations

import struct
from pathlib import Path

import pytest

from hoverlta.analysis.hover import analyze
from hoverlta.analysis.responses import step_responses
from hoverlta.analysis.steady_states import figure4_steady_states
from hoverlta.model.loader import load_vehicle
from hoverlta.paper.figures import paper_figure_responses
from hoverlta.plotting.responses import write_response_figure
from hoverlta.plotting.s_plane import write_mode_figure
from hoverlta.plotting.steady import write_steady_figure

CONFIGS = ("birotor", "trirotor", "quadrotor")


@pytest.fixture(scope="module")
def an():
    return {n: analyze(load_vehicle(n)) for n in CONFIGS}


def _png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()[:24]
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def _check_png(path: Path, min_w: int = 800, min_h: int = 500) -> None:
    assert path.exists() and path.stat().st_size > 10_000
    w, h = _png_size(path)
    assert min_w <= w <= 4000 and min_h <= h <= 3000, (w, h)
    assert not [p for p in path.parent.iterdir() if p.name.endswith(".tmp")]  # atomic: no debris


@pytest.mark.parametrize("figure", [6, 7, 8, 9])
def test_response_figures(an, tmp_path, figure) -> None:
    rs = paper_figure_responses(figure, analyses=an, dt=0.5)
    (path,) = write_response_figure(rs, tmp_path / f"fig{figure}.png")
    _check_png(path)
    w, h = _png_size(path)
    assert w > h  # 2 x 2 panels with the legend below


def test_response_figure_svg_and_png(an, tmp_path) -> None:
    rs = step_responses(an["trirotor"], "tail_lateral_cyclic", duration=60.0)
    paths = write_response_figure(rs, tmp_path / "tail", formats=["png", "svg"], units="si")
    assert [p.suffix for p in paths] == [".png", ".svg"]
    _check_png(paths[0])
    svg = paths[1].read_text()
    assert svg.lstrip().startswith("<?xml") and "</svg>" in svg and len(svg) > 10_000


def test_steady_figure(an, tmp_path) -> None:
    (path,) = write_steady_figure(figure4_steady_states(an["quadrotor"]), tmp_path / "fig4.png")
    _check_png(path)


def test_mode_figure(an, tmp_path) -> None:
    (path,) = write_mode_figure(an, tmp_path / "fig5.png")
    _check_png(path, min_w=1500, min_h=900)  # 2 x 3 s-plane panels


def test_bad_paths_raise(an, tmp_path) -> None:
    rs = step_responses(an["birotor"], "collective", duration=10.0)
    with pytest.raises(ValueError, match=r"\.png or \.svg"):
        write_response_figure(rs, tmp_path / "fig.jpg")
    with pytest.raises(ValueError, match="does not exist"):
        write_response_figure(rs, tmp_path / "missing" / "fig.png")
    with pytest.raises(ValueError, match="units"):
        write_response_figure(rs, tmp_path / "fig.png", units="imperial")
    assert list(tmp_path.iterdir()) == []


def test_coincident_roots_at_the_origin_share_one_label(tmp_path):
    """The CB at the CG: surge and a double pitch root at the origin are one label, not
    three printed over each other."""
    import re

    from matplotlib.text import Text

    from hoverlta.analysis.hover import analyze
    from hoverlta.model.loader import bundled_text, read_vehicle_text
    from hoverlta.plotting.s_plane import mode_figure

    text = re.sub(r"^Z_B = .*$", 'Z_B = "0 ft"', bundled_text("birotor"), flags=re.M)
    fig = mode_figure({"birotor": analyze(read_vehicle_text(text))})
    labels = [t.get_text() for t in fig.findobj(Text) if t.get_text().endswith("(origin)")]
    assert labels == ["surge, pitch x2 (origin)", "sway (origin)"]
