"""Small HTML building blocks for the self-contained report page."""

from __future__ import annotations

import base64
import html
import math
from pathlib import Path

CSS = """
body { font-family: system-ui, -apple-system, Segoe UI, Roboto, sans-serif; margin: 2em auto;
       max-width: 1500px; padding: 0 1em; color: #1a1a1a; line-height: 1.45; }
h1 { font-size: 1.6em; } h2 { margin-top: 2em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: right; vertical-align: top; }
th { background: #f3f3f3; } td.l, th.l { text-align: left; }
tr.agrees .status { color: #176117; } tr.differs .status { color: #a8321e; font-weight: 600; }
tr.input .status, tr.not-computed .status { color: #666; }
tr.differs td { background: #fff4f1; }
.reason { display: block; text-align: left; min-width: 20em; max-width: 32em;
          font-size: 0.92em; color: #333; }
.setting { display: block; text-align: left; min-width: 11em; font-size: 0.92em; }
figure { margin: 1.5em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #333; }
.note { background: #f7f7ef; border-left: 4px solid #c9c46b; padding: 0.5em 1em; }
code { background: #f3f3f3; padding: 0 0.2em; }
"""


def esc(text: object) -> str:
    """``str(text)`` escaped for HTML, quotes included.

    Parameters
    ----------
    text : object
        Anything; converted with ``str``.

    Returns
    -------
    str
    """
    return html.escape(str(text), quote=True)


def num(x: float | None, digits: int = 4) -> str:
    """A number for a table cell: ``digits`` significant digits, escaped.

    Parameters
    ----------
    x : float or None
        The value, in the unit of its column.
    digits : int
        Significant digits [-].

    Returns
    -------
    str
        ``"&ndash;"`` for ``None`` or a non-finite value, ``"0"`` for zero.
    """
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "&ndash;"
    if x == 0:
        return "0"
    return esc(f"{x:.{digits}g}")


def table(
    headers: list[str], rows: list[list[str]], row_classes: list[str] | None = None, left: int = 1
) -> str:
    """An HTML table; cells are already-escaped HTML; the first ``left`` columns align left."""
    head = "".join(f'<th class="{"l" if i < left else ""}">{h}</th>' for i, h in enumerate(headers))
    body = []
    for k, row in enumerate(rows):
        cls = f' class="{row_classes[k]}"' if row_classes else ""
        cells = "".join(
            f'<td class="{"l" if i < left else ""}">{c}</td>' for i, c in enumerate(row)
        )
        body.append(f"<tr{cls}>{cells}</tr>")
    return (
        f'<div style="overflow-x: auto"><table><thead><tr>{head}</tr></thead>'
        f"<tbody>{''.join(body)}</tbody></table></div>"
    )


def figure(png: Path, caption: str, svg_name: str | None = None) -> str:
    """An embedded PNG (base64) with a caption and a link to the SVG beside the page."""
    data = base64.b64encode(Path(png).read_bytes()).decode("ascii")
    link = f' (<a href="figures/{esc(svg_name)}">SVG</a>)' if svg_name else ""
    return (
        f'<figure><img alt="{esc(caption)}" src="data:image/png;base64,{data}">'
        f"<figcaption>{esc(caption)}{link}</figcaption></figure>"
    )


def page(title: str, body: str) -> str:
    """A complete, self-contained HTML page with the report's CSS.

    Parameters
    ----------
    title : str
        Page title (escaped here).
    body : str
        The page's HTML, inserted as given.

    Returns
    -------
    str
    """
    return (
        f'<!DOCTYPE html><html lang="en"><head><meta charset="utf-8">'
        f"<title>{esc(title)}</title><style>{CSS}</style></head><body>{body}</body></html>"
    )
