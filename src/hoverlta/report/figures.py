"""The paper's figures as the report draws them (PNG and SVG)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from hoverlta.analysis.reproduction import Context


@dataclass(frozen=True)
class FigureSpec:
    """One figure of the report.

    Attributes
    ----------
    stem : str
        File name without suffix.
    title, caption : str
        Short title (progress) and caption (page).
    section : str
        Where it goes on the page.
    draw : callable
        ``draw(ctx, path_stem) -> (png_path, svg_path)``.
    """

    stem: str
    title: str
    caption: str
    section: str
    draw: Callable[[Context, Path], tuple[Path, Path]]


FIGURES: list[FigureSpec] = []
