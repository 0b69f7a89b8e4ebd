"""The reports' "Nonlinear simulation" section: where a large input departs from the linear
answer (:func:`hoverlta.analysis.nonlinear_comparison.large_input_cases`).

Three cases of one vehicle, each a figure (linear solid, nonlinear dashed) and a table of
the signed peaks from trim, their ratio and the largest difference over the linear peak.
``hoverlta reproduce`` shows them for the quadrotor at full payload, ``hoverlta report``
for the vehicle of the report.
"""

from __future__ import annotations

from collections.abc import Sequence

from hoverlta.analysis.nonlinear_comparison import LargeInputCase
from hoverlta.analysis.response_results import OUTPUT_KINDS
from hoverlta.model.display import to_display
from hoverlta.plotting.responses import write_response_figure
from hoverlta.report.html import esc, num, table
from hoverlta.report.parallel import FigureSpec, png_svg

__all__ = ["SECTION", "case_specs", "nonlinear_section"]

SECTION = "nonlinear"
"""The section key of the figures."""
FORMATS = ("png", "svg")
_KINDS = {**OUTPUT_KINDS, "x": "length", "y": "length", "h": "length"}
_LINE_LABELS = {
    "gust_6.5knot": ("linear closed loop (solid)", "nonlinear closed loop (dashed)"),
}


def _draw(case: LargeInputCase, units: str):
    labels = _LINE_LABELS.get(case.key, ("linear, coupled model (solid)",
                                         "nonlinear 6-DOF (dashed)"))  # fmt: skip

    def draw(ctx, stem):
        return png_svg(write_response_figure(case.linear, stem, FORMATS, units=units,
                                             overlay=case.nonlinear, labels=labels))  # fmt: skip

    return draw


def case_specs(cases: Sequence[LargeInputCase], units: str) -> list[FigureSpec]:
    """The figures of the cases (file names ``nonlinear_<key>``)."""
    return [FigureSpec(f"nonlinear_{c.key.replace('.', '_')}", f"nonlinear: {c.title}",
                       f"{c.title}: {c.description}. Solid: linear; dashed: nonlinear.",
                       SECTION, _draw(c, units)) for c in cases]  # fmt: skip


def _value(x: float, output: str, system: str) -> str:
    kind = _KINDS.get(output, "dimensionless")
    if kind == "angular_velocity":
        value, unit = to_display(x, "angle", system)
        unit += "/s"
    else:
        value, unit = to_display(x, kind, system)
    return f"{num(value, 4)} {esc(unit)}"


def nonlinear_section(cases: Sequence[LargeInputCase], figures: str, system: str,
                      note: str = "") -> str:  # fmt: skip
    """HTML: the heading, per case its description and table, then the figures.

    Parameters
    ----------
    cases : sequence of LargeInputCase
    figures : str
        The section's figures, HTML.
    system : {"si", "us"}
        Display units (angles in degrees).
    note : str
        Text under the heading (already HTML), e.g. why a case is missing.
    """
    parts = ["<h2>Nonlinear simulation</h2>",
             "<p>Where a large input departs from the linear answer: each case flown in the "
             "nonlinear 6-DOF model of <code>hoverlta simulate</code> (docs/nonlinear.md) and "
             "in the linear model. Peaks are signed deviations from trim; the ratio is the "
             "nonlinear peak magnitude over the linear one; the difference is the largest "
             "|nonlinear - linear| over the run, relative to the linear peak.</p>",
             note]  # fmt: skip
    for c in cases:
        rows = [[esc(r["output"]), _value(r["linear_peak"], r["output"], system),
                 _value(r["nonlinear_peak"], r["output"], system), num(r["peak_ratio"], 3),
                 "&ndash;" if r["relative_difference"] is None
                 else esc(f"{100 * r['relative_difference']:.3g} %")] for r in c.rows]  # fmt: skip
        parts += [f"<h3>{esc(c.title)}</h3>", f"<p>{esc(c.description)}.</p>",
                  table(["output", "linear peak", "nonlinear peak", "ratio",
                         "largest difference"], rows)]  # fmt: skip
    parts.append(figures)
    return "\n".join(parts)
