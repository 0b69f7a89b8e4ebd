"""Pictures of design-sweep results: modes, control power and the feasible region.

:func:`sweep_plot` reads a results file (Parquet or CSV written by
``hoverlta sweep``) and draws one of

``modes``
    damping ratio and period of the oscillatory modes (pitch, roll) against
    one parameter (curves; scatter and median where other parameters or random
    draws vary too) or two (maps);
``control``
    the control power of the Table 2 mixings (initial accelerations per degree
    of control) and the heave thrust margin against a parameter;
``feasible``
    the variants meeting user limits such as ``pitch_damping_ratio>=0.05``:
    over two parameters a map of which limit fails first, over one the
    fraction of variants meeting them all;
a column name
    that column against one or two parameters.

Every axis, colour bar and legend carries its unit, in the display units of
the sweep's base vehicle (``Vehicle.display_units``; ``units="si"`` or
``"us"`` overrides): angles in degrees, control power per degree of control
(as the ``hoverlta analyze`` tables), payloads and empty masses as weights in
US units (lbf) and masses in SI (kg). The kind of quantity of each column
comes from the results file (Parquet field metadata; for CSV the sidecar
``<file>.units.json``), or, for older files, from the column's name; a column
whose unit is not known is labelled ``[SI]``. Every figure has a title and a
legend or colour bar, and files are written atomically
(:func:`hoverlta.plotting.style.write_figure`).
"""

from __future__ import annotations

import difflib
import json
import math
import re
import textwrap
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv
import pyarrow.parquet as pq
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.patches import Patch

from hoverlta.analysis.sweep.columns import EXTRA_KINDS, UNIT_KIND, column_kind, kind_unit
from hoverlta.analysis.sweep.store import read_units_sidecar
from hoverlta.core.constants import G0
from hoverlta.model.display import SI_UNIT, UNIT_SYSTEMS, display_unit, to_display
from hoverlta.model.errors import FieldProblem, InputError
from hoverlta.model.units import UnitError, from_si, mass_or_weight_to_kg
from hoverlta.plotting.style import COLORS as CONFIG_COLORS
from hoverlta.plotting.style import new_figure as _new_figure
from hoverlta.plotting.style import write_figure

__all__ = [
    "PLOT_KINDS",
    "Limit",
    "display_unit_of",
    "format_value",
    "parse_limit",
    "pretty_unit",
    "sweep_figure",
    "sweep_plot",
]

PLOT_KINDS = ("modes", "control", "feasible")

_OPS = {
    ">=": np.greater_equal,
    "<=": np.less_equal,
    ">": np.greater,
    "<": np.less,
    "==": None,
    "!=": None,
}
_LIMIT = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_.]*)\s*(>=|<=|==|!=|>|<)\s*(.+?)\s*$")

CONTROL_PANELS = (
    ("collective_w_dot", "heave: collective"),
    ("differential_longitudinal_collective_q_dot", "pitch: differential longitudinal collective"),
    ("differential_lateral_collective_p_dot", "roll: differential lateral collective"),
    ("differential_cyclic_r_dot", "yaw: differential cyclic"),
    ("thrust_margin", "heave thrust margin (trimmed max thrust - load)"),
)

_EXTRA = (
    "#1f77b4",
    "#d62728",
    "#2ca02c",
    "#9467bd",
    "#ff7f0e",
    "#8c564b",
    "#e377c2",
    "#7f7f7f",
    "#bcbd22",
    "#17becf",
)


def new_figure(width: float, height: float):
    """A figure with constrained layout (colour bars and titles never overlap) [inches]."""
    fig = _new_figure(width, height)
    fig.set_layout_engine("constrained")
    return fig


# --------------------------------------------------------------------------- units


def _valid_kind(kind: str | None) -> str | None:
    return kind if kind in SI_UNIT or kind in EXTRA_KINDS else None


def display_unit_of(kind: str | None, system: str) -> tuple[float, str]:
    """Factor from the stored SI value to the shown value, and the shown unit.

    Parameters
    ----------
    kind : str or None
        Kind of quantity of a column (:mod:`hoverlta.analysis.sweep.columns`);
        None if not known (then the value is shown as stored, unit ``"SI"``).
    system : {"si", "us"}

    Returns
    -------
    tuple of (float, str)
        ``shown = stored * factor``; the unit as pint writes it (``"-"`` for a
        dimensionless quantity, ``""`` for text, flags and indices).
    """
    if kind is None:
        return 1.0, "SI"
    if kind in ("text", "flag", "index"):
        return 1.0, ""
    if kind in ("dimensionless", "count"):
        return 1.0, "-"
    us = system == "us"
    if kind == "weight":  # a mass given as a mass or a weight: lbf in US units, as files give it
        return (from_si(G0, "lbf"), "lbf") if us else (1.0, "kg")
    if kind == "per_length_time":  # rad/s^2 per m/s (M_w)
        return (1.0 / from_si(1.0, "ft"), "rad/(s ft)") if us else (1.0, "rad/(s m)")
    if kind in EXTRA_KINDS:
        return 1.0, EXTRA_KINDS[kind]
    factor, unit = to_display(1.0, kind, system)
    return factor, unit or "-"


def pretty_unit(unit: str) -> str:
    """A unit for a label: ``"ft/s^2/deg"`` -> ``"ft/s² per deg"``,
    ``"slug*ft^2"`` -> ``"slug ft²"``."""
    u = unit.replace("^2", "²").replace("^3", "³").replace("*", " ")
    if u.count("/") >= 2 and u.endswith("/deg"):
        u = u[: -len("/deg")] + " per deg"
    return u


def format_value(value: float, unit: str = "") -> str:
    """A value for a legend or title: four significant digits, no exponent between 1e-3
    and 1e7 (``format_value(6.5, "deg")`` -> ``"6.5 deg"``, ``format_value(14000, "lbf")``
    -> ``"14000 lbf"``)."""
    v = float(value)
    if v == 0 or not math.isfinite(v):
        text = "0" if v == 0 else str(v)
    elif 1e-3 <= abs(v) < 1e7:
        digits = max(0, 3 - math.floor(math.log10(abs(v))))
        text = f"{v:.{digits}f}"
        if "." in text:
            text = text.rstrip("0").rstrip(".")
        if text == "-0":
            text = "0"
    else:
        text = f"{v:.4g}"
    unit = pretty_unit(unit) if unit not in ("", "-") else ""
    return f"{text} {unit}".strip()


def _units_hint(kind: str) -> str:
    """Units a value of ``kind`` may be written in, for messages."""
    if kind == "weight":
        return "a weight or a mass, e.g. '5000 lbf' or '2000 kg' (a bare number is kg)"
    si = kind_unit(kind)
    shown = []
    for system in UNIT_SYSTEMS:
        u = display_unit(kind, system) if kind in SI_UNIT else EXTRA_KINDS[kind]
        if u and u not in shown:
            shown.append(u)
    if si and si not in shown:
        shown.append(si)
    if not shown:
        return "a plain number"
    return f"a value in {' or '.join(shown)} (a bare number is {si or 'a plain number'})"


def _value_si(text: str, kind: str | None, column: str, where: str) -> float:
    """A limit's value in the column's SI unit: a bare number is SI, else converted."""
    try:
        return float(text)
    except ValueError:
        pass

    def bad(reason: str) -> InputError:
        return InputError([FieldProblem(where, f"{column}: cannot read {text!r}: {reason}")])

    if kind is None:
        raise bad("the unit of this column is not known; give a bare number in SI units")
    if kind in ("text", "flag", "index"):
        raise bad("give a plain number")
    if kind == "weight":
        try:
            return mass_or_weight_to_kg(text, G0)
        except UnitError:
            raise bad(f"expected {_units_hint(kind)}") from None
    from hoverlta.model.units import registry

    target = kind_unit(kind).replace(" ", "*") or "dimensionless"
    try:
        value = float(registry().Quantity(text).to(target).magnitude)
    except Exception:  # pint parse and dimensionality errors
        raise bad(f"expected {_units_hint(kind)}") from None
    if not math.isfinite(value):
        raise bad("the value must be finite")
    return value


class Limit:
    """A requirement ``column OP value`` on sweep results (SI value).

    Attributes
    ----------
    column, op : str
    value : float or str
        SI value (text for text columns).
    text : str
        As written by the user.
    kind : str or None
        The column's kind of quantity (None: unknown).
    """

    def __init__(self, column: str, op: str, value, text: str, kind: str | None = None):
        self.column, self.op, self.value, self.text = column, op, value, text
        self.kind = kind

    def shown(self, system: str) -> str:
        """The requirement in display units, e.g. ``"Z_B>=24 ft"``."""
        if isinstance(self.value, str):
            return f"{self.column}{self.op}{self.value}"
        f, unit = display_unit_of(self.kind, system)
        return f"{self.column}{self.op}{format_value(self.value * f, unit)}"

    def holds(self, v: np.ndarray) -> np.ndarray:
        """Where the requirement is met (a null value never meets it)."""
        if isinstance(self.value, str):  # text columns: == and != only
            eq = np.array([x == self.value for x in v], dtype=bool)
            return eq if self.op == "==" else ~eq & np.array([x is not None for x in v])
        with np.errstate(invalid="ignore"):
            if self.op == "==":
                ok = np.isclose(v, self.value, rtol=1e-9, atol=1e-12)
            elif self.op == "!=":
                ok = ~np.isclose(v, self.value, rtol=1e-9, atol=1e-12)
            else:
                ok = _OPS[self.op](v, self.value)
        return ok & np.isfinite(v)


def _no_column(name: str, columns, parameters, where: str) -> InputError:
    close = difflib.get_close_matches(name, list(columns), n=3, cutoff=0.6)
    hint = f" (did you mean {' or '.join(repr(c) for c in close)}?)" if close else ""
    params = ", ".join(parameters) if parameters else "none"
    return InputError(
        [
            FieldProblem(
                where,
                f"no column {name!r} in the results{hint}; parameters: {params}; "
                "figure columns: docs/sweeps.md section 4",
            )
        ]
    )


def parse_limit(
    text: str,
    units: dict[str, str],
    where: str = "--limit",
    strings: frozenset = frozenset(),
    kinds: dict[str, str | None] | None = None,
    parameters: tuple[str, ...] = (),
) -> Limit:
    """Parse ``"pitch_damping_ratio>=0.05"``; a unit may follow (``"Z_B==24 ft"``,
    ``"payload==5000 lbf"``, ``"rotor.twist==6.5 deg"``), a bare number is SI.

    Parameters
    ----------
    text : str
    units : dict of str to str
        Column -> SI unit (the columns of the results).
    where : str
        The option, for messages.
    strings : frozenset
        Text columns (``==`` and ``!=`` only).
    kinds : dict of str to str or None, optional
        Column -> kind of quantity; by default from the name
        (:func:`hoverlta.analysis.sweep.columns.column_kind`) or the unit.
    parameters : tuple of str
        The sweep's parameters, for the message about an unknown column.

    Raises
    ------
    InputError
        Bad syntax, an unknown column, a value in the wrong unit.
    """
    m = _LIMIT.match(text)
    if not m:
        raise InputError(
            [
                FieldProblem(
                    where,
                    f"cannot read {text!r}: write COLUMN OP VALUE "
                    "with OP one of >=, <=, >, <, ==, != "
                    "(e.g. pitch_damping_ratio>=0.05)",
                )
            ]
        )
    col, op, value = m.groups()
    if col not in units:
        raise _no_column(col, units, parameters, where)
    if col in strings:
        if op not in ("==", "!="):
            raise InputError([FieldProblem(where, f"{col!r} is text: use == or !=")])
        return Limit(col, op, value.strip("\"'"), text.strip(), "text")
    if kinds is not None:
        kind = kinds.get(col)
    else:
        kind = _valid_kind(column_kind(col) or UNIT_KIND.get(units[col]))
    return Limit(col, op, _value_si(value, kind, col, where), text.strip(), kind)


# --------------------------------------------------------------------------- data


def _bundled_display_units(sweep: dict) -> str | None:
    """Display units of a sweep's bundled base vehicles (files without the metadata)."""
    from hoverlta.model.loader import BUNDLED, load_vehicle

    names = sweep.get("base") or []
    if not names or not all(isinstance(n, str) and n in BUNDLED for n in names):
        return None
    try:
        return load_vehicle(names[0]).display_units
    except Exception:  # pragma: no cover - a bundled vehicle always loads
        return None


class _Data:
    """Columns of a results file as float arrays (NaN for null), with units and kinds."""

    def __init__(self, path: Path, units: str | None = None):
        if not path.exists():
            raise InputError([FieldProblem("RESULTS", f"no such file {path}")])
        if path.is_dir():
            raise InputError([FieldProblem("RESULTS", f"{path} is a directory")])
        suffix = path.suffix.lower()
        sidecar = None
        try:
            if suffix in (".parquet", ".pq"):
                self.schema = pq.read_schema(path)
                self._read = lambda cols: pq.read_table(path, columns=cols)
            elif suffix == ".csv":
                table = pacsv.read_csv(path)
                self.schema = table.schema
                self._read = lambda cols: table.select(cols)
                sidecar = read_units_sidecar(path)
            else:
                raise InputError(
                    [FieldProblem("RESULTS", f"{path}: results must be .parquet or .csv")]
                )
        except (pa.ArrowInvalid, OSError) as exc:
            reason = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise InputError(
                [FieldProblem("RESULTS", f"{path}: cannot read the results ({reason})")]
            ) from None
        self.path = path
        side_cols = (sidecar or {}).get("columns", {})
        self.units: dict[str, str] = {}
        self.kinds: dict[str, str | None] = {}
        self.strings = frozenset(f.name for f in self.schema if pa.types.is_string(f.type))
        for f in self.schema:
            meta = {k.decode(): v.decode() for k, v in (f.metadata or {}).items()}
            meta.update(side_cols.get(f.name, {}) if isinstance(side_cols, dict) else {})
            kind = _valid_kind(meta.get("kind")) or _valid_kind(column_kind(f.name))
            if kind is None and "unit" in meta:
                kind = _valid_kind(UNIT_KIND.get(meta["unit"]))
            if kind is None and f.name in self.strings:
                kind = "text"
            self.kinds[f.name] = kind
            self.units[f.name] = meta.get("unit", kind_unit(kind) if kind else "")
        meta = self.schema.metadata or {}
        if sidecar is not None and isinstance(sidecar.get("sweep"), dict):
            self.sweep = sidecar["sweep"]
        else:
            self.sweep = json.loads(meta.get(b"hoverlta.sweep", b"{}").decode() or "{}")
        names = [f.name for f in self.schema]
        if "variant" in names and "feasible" in names:
            self.parameters = tuple(names[names.index("variant") + 1 : names.index("feasible")])
        else:
            self.parameters = tuple(p.get("name", "") for p in self.sweep.get("parameters", []))
        if units is None:
            units = meta.get(b"hoverlta.display_units", b"").decode() or None
        if units is None and sidecar is not None:
            units = sidecar.get("display_units")
        if units is None:
            units = _bundled_display_units(self.sweep)
        self.system = units if units in UNIT_SYSTEMS else "si"
        self._cache: dict[str, np.ndarray] = {}
        self.rows = None
        self.selection: list[str] = []

    def limit(self, text: str, where: str) -> Limit:
        return parse_limit(text, self.units, where, self.strings, self.kinds, self.parameters)

    def column(self, name: str, where: str = "--x") -> np.ndarray:
        if name not in self.units:
            raise _no_column(name, self.units, self.parameters, where)
        if name not in self._cache:
            col = self._read([name]).column(name)
            if pa.types.is_boolean(col.type):
                arr = col.to_numpy(zero_copy_only=False).astype(float)
            elif pa.types.is_string(col.type) or pa.types.is_dictionary(col.type):
                arr = np.array(col.to_pylist(), dtype=object)
            else:
                arr = col.cast(pa.float64()).fill_null(np.nan).to_numpy(zero_copy_only=False)
            self._cache[name] = arr
        arr = self._cache[name]
        return arr if self.rows is None else arr[self.rows]

    def select(self, limits: list[Limit]) -> None:
        """Keep the variants meeting every selection; ``==`` snaps to the nearest value."""
        keep = None
        self.selection = []
        for lim in limits:
            v = self.column(lim.column, "--where")
            if lim.op == "==" and v.dtype != object and not isinstance(lim.value, str):
                values = np.unique(v[np.isfinite(v)])
                if values.size:
                    lim = Limit(
                        lim.column,
                        "==",
                        float(values[np.argmin(np.abs(values - lim.value))]),
                        lim.text,
                        lim.kind,
                    )
            ok = lim.holds(v)
            if isinstance(lim.value, str) and lim.op == "==" and not ok.any():
                present = sorted({str(x) for x in v if x is not None})
                raise InputError(
                    [
                        FieldProblem(
                            "--where",
                            f"{lim.text}: no variant has {lim.column} {lim.value!r} "
                            f"(values: {', '.join(present)})",
                        )
                    ]
                )
            keep = ok if keep is None else keep & ok
            if not keep.any():
                raise InputError(
                    [
                        FieldProblem(
                            "--where",
                            f"no variant satisfies the selection "
                            f"({', '.join([*self.selection, lim.shown(self.system)])})",
                        )
                    ]
                )
            if lim.op == "==":
                self.selection.append(f"{lim.column} = {self.value_text(lim.column, lim.value)}")
            else:
                self.selection.append(lim.shown(self.system))
        if keep is not None:
            self.rows = np.flatnonzero(keep)
            if self.rows.size == 0:
                raise InputError([FieldProblem("--where", "no variant satisfies the selection")])

    def display(self, name: str) -> tuple[float, str]:
        """Factor from the stored SI value to the shown value, and the shown unit (pretty)."""
        f, unit = display_unit_of(self.kinds.get(name), self.system)
        return f, pretty_unit(unit)

    def value_text(self, name: str, value) -> str:
        """A stored value as shown in a legend or title: ``"6.5 deg"``, ``"5000 lbf"``."""
        if isinstance(value, str):
            return value
        f, unit = display_unit_of(self.kinds.get(name), self.system)
        return format_value(value * f, unit)

    def scattered(self, name: str) -> bool:
        """Whether ``name`` takes random values (no curve through it; points and medians).

        A random parameter of the sweep, any column but the grid parameters when the
        sweep has random parameters, or, in files without the sweep definition, a
        parameter column whose values form no linear or geometric grid.
        """
        params = {p.get("name"): p.get("mode") for p in self.sweep.get("parameters", [])}
        if params:
            if params.get(name) == "random":
                return True
            return name not in params and "random" in params.values()
        if name not in self.parameters:
            return False
        u = np.unique(self.column(name, "--x"))
        u = u[np.isfinite(u)]
        if u.size <= 60:
            return False
        step = np.diff(u)
        if step.max() <= step.min() * (1 + 1e-6):
            return False
        if u[0] > 0:
            ratio = np.diff(np.log(u))
            return not ratio.max() <= ratio.min() * (1 + 1e-6)
        return True

    def label(self, name: str) -> str:
        """An axis label: ``"payload [lbf]"``, ``"pitch_damping_ratio [-]"``, ``"x [SI]"``."""
        _, unit = self.display(name)
        return f"{name} [{unit}]" if unit else name


# --------------------------------------------------------------------------- helpers


def _numeric(d: _Data, name: str, where: str) -> np.ndarray:
    v = d.column(name, where)
    if v.dtype == object:
        raise InputError([FieldProblem(where, f"column {name!r} is not numeric")])
    f, _ = d.display(name)
    return v * f


def _groups(d: _Data, color: str | None):
    """(label, row mask, colour) per curve: one per value of ``color``, or all rows.

    Vehicle names get hoverlta's colours of the configurations (birotor blue,
    trirotor red, quadrotor green), as in the other figures.
    """
    if color is None:
        return [(None, slice(None), _EXTRA[0])]
    v = d.column(color, "--color")
    values = np.unique(v[~_isnull(v)]) if v.dtype != object else np.unique(v.astype(str))
    if values.size > len(_EXTRA):
        raise InputError(
            [
                FieldProblem(
                    "--color",
                    f"{color!r} has {values.size} values; at most "
                    f"{len(_EXTRA)} curves (use --where to select)",
                )
            ]
        )
    if v.dtype == object:  # text: in the order of the sweep file (birotor, trirotor, ...)
        order = next(
            (p.get("values") for p in d.sweep.get("parameters", []) if p.get("name") == color),
            None,
        )
        if order:
            rank = {str(x): i for i, x in enumerate(order)}
            values = sorted(values, key=lambda x: (rank.get(x, len(rank)), x))
    out = []
    free = [c for c in _EXTRA if v.dtype != object or c not in CONFIG_COLORS.values()]
    for gi, val in enumerate(values):
        if v.dtype == object and val in CONFIG_COLORS:
            c = CONFIG_COLORS[val]
        else:
            c = free[gi % len(free)]
        out.append((f"{color} = {d.value_text(color, val)}", v == val, c))
    return out


def _note_missing(ax, missing: list[str], why: str) -> None:
    """Say in a panel which curves have no values (instead of silently leaving them out)."""
    if not missing:
        return
    if missing == [None]:
        text = f"no values: {why}"
        ax.text(
            0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center",
            fontsize=9, color="0.3", wrap=True,
        )  # fmt: skip
        return
    text = f"no values for {', '.join(m for m in missing if m)} ({why})"
    ax.text(
        0.01, 0.97, text, transform=ax.transAxes, ha="left", va="top", fontsize=7.5,
        color="0.3", bbox={"facecolor": "white", "alpha": 0.8, "lw": 0, "pad": 1.5},
    )  # fmt: skip


def _tidy(ax) -> None:
    """Tick labels without long runs of zeros: 2e-4 as 2 x 10^-4 (offset on the axis)."""
    for axis in ("x", "y"):
        try:
            ax.ticklabel_format(axis=axis, style="sci", scilimits=(-3, 5), useMathText=True)
        except AttributeError:  # not a scalar formatter (log axis)
            pass


def _tidy_bar(bar) -> None:
    fmt = bar.formatter
    if hasattr(fmt, "set_powerlimits"):
        fmt.set_powerlimits((-3, 5))
        fmt.set_useMathText(True)
        bar.update_ticks()


def _isnull(v):
    return np.array([x is None for x in v]) if v.dtype == object else ~np.isfinite(v)


def _curve(ax, x, v, label, color, marker=None, scattered=False):
    """A line through the values; where one x has several values (other parameters, random
    draws), or x itself is random (``scattered``), the points, their median and the
    10-90 % band."""
    ok = np.isfinite(x) & np.isfinite(v)
    x, v = x[ok], v[ok]
    if x.size == 0:
        return False
    ux, inv = np.unique(x, return_inverse=True)
    if ux.size == x.size and not (scattered and x.size > 30):  # one value per x: a curve
        order = np.argsort(x)
        ax.plot(x[order], v[order], color=color, lw=1.8, label=label, marker=marker, ms=3)
        return True
    if ux.size > 0.5 * x.size or ux.size > 400:  # scattered x: bin it
        edges = np.linspace(x.min(), x.max(), 31)
        inv = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, 29)
        ux = 0.5 * (edges[:-1] + edges[1:])
    ax.scatter(x, v, s=4, color=color, alpha=0.15, lw=0, rasterized=True)
    order = np.argsort(inv, kind="stable")
    bounds = np.searchsorted(inv[order], np.arange(ux.size + 1))
    med, lo, hi, xs = [], [], [], []
    for k in range(ux.size):
        seg = v[order[bounds[k] : bounds[k + 1]]]
        if seg.size:
            xs.append(ux[k])
            med.append(np.median(seg))
            lo.append(np.percentile(seg, 10))
            hi.append(np.percentile(seg, 90))
    ax.fill_between(xs, lo, hi, color=color, alpha=0.18, lw=0)
    ax.plot(xs, med, color=color, lw=1.8, label=f"{label + ': ' if label else ''}median, 10-90 %")
    return True


def _grid(x, y, v):
    """Values on the (x, y) grid if the points form one: (ux, uy, V, per-cell count) or None."""
    ux, ix = np.unique(x, return_inverse=True)
    uy, iy = np.unique(y, return_inverse=True)
    if ux.size * uy.size > 4_000_000 or ux.size > 2000 or uy.size > 2000:
        return None
    if ux.size * uy.size > 4 * x.size:  # scattered points, not a grid
        return None
    cell = ix * uy.size + iy
    count = np.bincount(cell, minlength=ux.size * uy.size)
    if count.max() == 1:
        V = np.full(ux.size * uy.size, np.nan)
        V[cell] = v
    else:  # several variants per cell: the median
        V = np.full(ux.size * uy.size, np.nan)
        order = np.argsort(cell, kind="stable")
        bounds = np.searchsorted(cell[order], np.arange(ux.size * uy.size + 1))
        for k in np.flatnonzero(count):
            seg = v[order[bounds[k] : bounds[k + 1]]]
            seg = seg[np.isfinite(seg)]
            V[k] = np.median(seg) if seg.size else np.nan
    return ux, uy, V.reshape(ux.size, uy.size).T, int(count.max())


def _map(fig, ax, x, y, v, label, cmap="viridis", norm=None, why="null for every variant shown"):
    if not np.any(np.isfinite(v)):  # nothing to colour: say so, no meaningless colour bar
        ax.set_xlim(np.nanmin(x), np.nanmax(x))
        ax.set_ylim(np.nanmin(y), np.nanmax(y))
        _note_missing(ax, [None], why)
        return None
    g = _grid(x, y, v)
    if g is not None:
        ux, uy, V, per_cell = g
        im = ax.pcolormesh(ux, uy, np.ma.masked_invalid(V), shading="nearest", cmap=cmap, norm=norm)
    else:
        ok = np.isfinite(v)
        im = ax.scatter(x[ok], y[ok], c=v[ok], s=6, cmap=cmap, norm=norm, lw=0, rasterized=True)
        per_cell = 1
    if norm is None:
        bar = fig.colorbar(im, ax=ax)
        bar.set_label(label + (f" (median of {per_cell} per cell)" if per_cell > 1 else ""))
        _tidy_bar(bar)
    null = ~np.isfinite(v)
    if np.any(null) and g is None:
        ax.scatter(x[null], y[null], s=6, color="0.8", lw=0, label="undefined")
    return im


def _title(d: _Data, what: str, title: str | None) -> str:
    if title:
        return title
    name = d.sweep.get("name") or d.path.stem
    head = textwrap.fill(f"{name}: {what}", 95)
    where = textwrap.fill(f"({', '.join(d.selection)})", 95) if d.selection else ""
    return head + (f"\n{where}" if where else "")


def _default_out(results: Path, kind: str, x: str, y: str | None, fmt: str) -> Path:
    tag = "-".join(t.replace(".", "_") for t in (kind, x, y) if t)
    return results.with_name(f"{results.stem}-{tag}.{fmt}")


# --------------------------------------------------------------------------- figures


def _draw_groups(ax, xs, v, groups, label, scattered, why) -> bool:
    """One curve per group; a note names the groups without values. True if any was drawn."""
    missing = []
    for glabel, rows, color in groups:
        if not _curve(ax, xs[rows], v[rows], glabel or label, color, scattered=scattered):
            missing.append(glabel)
    if len(missing) < len(groups):
        _note_missing(ax, missing, why)
    else:
        _note_missing(ax, [None], why)
        ax.set_yticks([])  # no scale for nothing
    _tidy(ax)
    return len(missing) < len(groups)


def _modes_1d(d, x, modes, groups, title):
    fig = new_figure(5.0 * len(modes) + 1.0, 6.4)
    axes = np.atleast_2d(fig.subplots(2, len(modes), sharex=True, squeeze=False))
    xs = _numeric(d, x, "--x")
    drew = False
    scattered = d.scattered(x)
    for mi, mode in enumerate(modes):
        ax_z, ax_t = axes[0, mi], axes[1, mi]
        z = d.column(f"{mode}_damping_ratio", "--mode")
        t = d.column(f"{mode}_period", "--mode")
        drew |= _draw_groups(
            ax_z, xs, z, groups, None, scattered, "not oscillatory, or cannot hover"
        )
        _draw_groups(ax_t, xs, t, groups, None, scattered, "not oscillatory, or cannot hover")
        ax_z.set_title(f"{mode} mode", fontsize=10)
        ax_z.set_ylabel("damping ratio ζ [-]")
        ax_t.set_ylabel("period [s]")
        ax_t.set_xlabel(d.label(x))
        for ax in (ax_z, ax_t):
            ax.grid(True, alpha=0.3)
    if not drew:
        raise InputError([FieldProblem("--x", "no feasible variant has these modes")])
    if any(g[0] for g in groups) or any(len(ax.collections) for ax in axes.ravel()):
        axes[0, -1].legend(fontsize=8, loc="best")
    fig.suptitle(_title(d, "damping ratio and period of the oscillatory modes", title), fontsize=11)
    return fig


def _modes_2d(d, x, y, modes, title):
    fig = new_figure(11.0, 4.4 * len(modes))
    axes = np.atleast_2d(fig.subplots(len(modes), 2))
    xs, ys = _numeric(d, x, "--x"), _numeric(d, y, "--y")
    for mi, mode in enumerate(modes):
        for ci, (prop, lab) in enumerate(
            (("damping_ratio", "damping ratio ζ [-]"), ("period", "period [s]"))
        ):
            ax = axes[mi, ci]
            v = d.column(f"{mode}_{prop}", "--mode")
            _map(fig, ax, xs, ys, v, f"{mode} {lab}", cmap="viridis" if ci == 0 else "magma")
            _tidy(ax)
            ax.set_title(f"{mode} mode: {lab.split(' [')[0]}", fontsize=10)
            ax.set_xlabel(d.label(x))
            ax.set_ylabel(d.label(y))
    fig.suptitle(
        _title(d, "oscillatory modes (grey/blank: not oscillatory or infeasible)", title),
        fontsize=11,
    )
    return fig


def _control(d, x, y, groups, title):
    if y is not None:
        fig = new_figure(11.0, 9.6)
        axes = fig.subplots(3, 2).ravel()
        xs, ys = _numeric(d, x, "--x"), _numeric(d, y, "--y")
        for ax, (col, what) in zip(axes, CONTROL_PANELS, strict=False):
            v = _numeric(d, col, "--kind")
            why = "cannot hover" if col == "thrust_margin" else "the layout cannot form this mixing"
            _map(fig, ax, xs, ys, v, f"[{d.display(col)[1]}]", why=why)
            ax.set_title(f"{what}\n{col}", fontsize=8)
            _tidy(ax)
            ax.set_xlabel(d.label(x))
            ax.set_ylabel(d.label(y))
        axes[-1].axis("off")
        fig.suptitle(
            _title(
                d, "control power per degree of control (blank: not defined or cannot hover)", title
            ),
            fontsize=11,
        )
        return fig
    fig = new_figure(8.0, 10.5)
    axes = fig.subplots(len(CONTROL_PANELS), 1, sharex=True)
    xs = _numeric(d, x, "--x")
    scattered = d.scattered(x)
    for ax, (col, what) in zip(axes, CONTROL_PANELS, strict=True):
        v = _numeric(d, col, "--kind")
        why = "cannot hover" if col == "thrust_margin" else "the layout cannot form this mixing"
        _draw_groups(ax, xs, v, groups, what, scattered, why)
        unit = d.display(col)[1]
        ax.set_ylabel(f"[{unit}]", fontsize=9)
        ax.set_title(f"{what}: {col}", fontsize=9, loc="left")
        ax.grid(True, alpha=0.3)
        if col == "thrust_margin":
            ax.axhline(0.0, color="0.3", lw=0.8)
    if any(g[0] for g in groups) or any(len(ax.collections) for ax in axes):
        axes[0].legend(fontsize=8, loc="best")
    axes[-1].set_xlabel(d.label(x))
    fig.suptitle(
        _title(d, "control power: initial acceleration per degree of control", title), fontsize=11
    )
    return fig


def _status(d, limits: list[Limit]) -> tuple[np.ndarray, list[str]]:
    """Per variant: 0 meets every limit, k fails limit k first, L+1 infeasible."""
    feasible = d.column("feasible", "--kind") > 0.5
    cat = np.zeros(feasible.size, dtype=int)
    open_ = feasible.copy()
    for k, lim in enumerate(limits, start=1):
        fail = open_ & ~lim.holds(d.column(lim.column, "--limit"))
        cat[fail] = k
        open_ &= ~fail
    cat[~feasible] = len(limits) + 1
    labels = ["meets all limits"] + [f"misses {lim.shown(d.system)}" for lim in limits]
    labels.append("cannot hover (untrimmable or invalid)")
    return cat, labels


def _feasible(d, x, y, limits, groups, title):
    if not limits:
        raise InputError([FieldProblem("--limit", "the feasible plot needs at least one limit")])
    cat, labels = _status(d, limits)
    xs = _numeric(d, x, "--x")
    shown = ", ".join(lim.shown(d.system) for lim in limits)
    what = "feasible region for " + shown
    if y is None:
        what = "share of variants meeting " + shown
    if y is not None:
        ys = _numeric(d, y, "--y")
        fig = new_figure(8.5, 6.2)
        ax = fig.subplots()
        colors = ["#2ca02c"] + [_EXTRA[(3 + k) % len(_EXTRA)] for k in range(len(limits))]
        colors.append("#7f7f7f")
        cmap = ListedColormap(colors)
        norm = BoundaryNorm(np.arange(len(colors) + 1) - 0.5, len(colors))
        g = _grid(xs, ys, cat.astype(float))
        if g is not None and g[3] > 1:  # several variants per point: fraction meeting limits
            ux, uy, V, n = _grid_mean(xs, ys, (cat == 0).astype(float))
            im = ax.pcolormesh(ux, uy, V, shading="nearest", cmap="RdYlGn", vmin=0, vmax=1)
            bar = fig.colorbar(im, ax=ax)
            bar.set_label(f"fraction of variants meeting all limits ({n} per point)")
            _tidy_bar(bar)
        else:
            if len(limits) > 1:
                what += " (colour: first limit missed)"
            if g is not None:
                ux, uy, V, _ = g
                ax.pcolormesh(
                    ux, uy, np.ma.masked_invalid(V), shading="nearest", cmap=cmap, norm=norm
                )
            else:
                ax.scatter(xs, ys, c=cat, s=6, cmap=cmap, norm=norm, lw=0, rasterized=True)
            present = set(np.unique(cat).tolist())
            handles = [
                Patch(color=colors[k], label=labels[k]) for k in range(len(labels)) if k in present
            ]
            # below the map, never over it
            fig.legend(
                handles=handles, fontsize=8, loc="outside lower center",
                ncols=min(len(handles), 2), frameon=False,
            )  # fmt: skip
        _tidy(ax)
        ax.set_xlabel(d.label(x))
        ax.set_ylabel(d.label(y))
        ax.set_title(_title(d, what, title), fontsize=10)
        return fig
    fig = new_figure(7.5, 4.6)
    ax = fig.subplots()
    scattered = d.scattered(x)
    for glabel, rows, color in groups:
        ok = (cat[rows] == 0).astype(float)
        xr = xs[rows]
        if xr.size == 0:
            continue
        ux, inv = np.unique(xr, return_inverse=True)
        if ux.size == xr.size and (ux.size > 60 or (scattered and ux.size > 30)):  # random x
            edges = np.linspace(xr.min(), xr.max(), 31)
            inv = np.clip(np.searchsorted(edges, xr, side="right") - 1, 0, 29)
            ux = 0.5 * (edges[:-1] + edges[1:])
        frac = np.bincount(inv, weights=ok, minlength=ux.size)
        cnt = np.bincount(inv, minlength=ux.size)
        has = cnt > 0
        ax.plot(
            ux[has],
            frac[has] / cnt[has],
            color=color,
            lw=1.8,
            marker="o",
            ms=3,
            label=glabel or "all variants",
        )
    ax.set_ylim(-0.03, 1.03)
    _tidy(ax)
    ax.set_ylabel("fraction meeting all limits [-]")
    ax.set_xlabel(d.label(x))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    ax.set_title(_title(d, what, title), fontsize=10)
    return fig


def _grid_mean(x, y, v):
    ux, ix = np.unique(x, return_inverse=True)
    uy, iy = np.unique(y, return_inverse=True)
    cell = ix * uy.size + iy
    s = np.bincount(cell, weights=v, minlength=ux.size * uy.size)
    c = np.bincount(cell, minlength=ux.size * uy.size)
    with np.errstate(invalid="ignore"):
        V = (s / c).reshape(ux.size, uy.size).T
    return ux, uy, V, int(c.max())


def _column_plot(d, x, y, col, groups, title):
    v = _numeric(d, col, "--kind")
    if y is not None:
        fig = new_figure(8.5, 6.2)
        ax = fig.subplots()
        _map(fig, ax, _numeric(d, x, "--x"), _numeric(d, y, "--y"), v, d.label(col))
        _tidy(ax)
        ax.set_xlabel(d.label(x))
        ax.set_ylabel(d.label(y))
    else:
        fig = new_figure(7.5, 4.6)
        ax = fig.subplots()
        xs = _numeric(d, x, "--x")
        _draw_groups(ax, xs, v, groups, col, d.scattered(x), "null for these variants")
        ax.set_xlabel(d.label(x))
        ax.set_ylabel(d.label(col))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    ax.set_title(_title(d, col, title), fontsize=10)
    return fig


def sweep_figure(
    results: str | Path,
    *,
    x: str,
    y: str | None = None,
    kind: str = "modes",
    modes: tuple[str, ...] = ("pitch", "roll"),
    color: str | None = None,
    limits: list[str] | None = None,
    where: list[str] | None = None,
    title: str | None = None,
    units: str | None = None,
):
    """The figure of :func:`sweep_plot` (a :class:`matplotlib.figure.Figure`), not written."""
    if units is not None and units not in UNIT_SYSTEMS:
        raise InputError([FieldProblem("--units", f"{units!r}: use si or us")])
    d = _Data(Path(results), units)
    d.select([d.limit(w, "--where") for w in (where or [])])
    lims = [d.limit(t, "--limit") for t in (limits or [])]
    for m in modes:
        if m not in ("pitch", "roll"):
            raise InputError([FieldProblem("--mode", f"{m!r}: use pitch or roll")])
    if kind not in PLOT_KINDS and kind not in d.units:
        close = difflib.get_close_matches(kind, [*PLOT_KINDS, *d.units], n=2, cutoff=0.6)
        hint = f" (did you mean {' or '.join(repr(c) for c in close)}?)" if close else ""
        raise InputError(
            [
                FieldProblem(
                    "--kind",
                    f"{kind!r}: must be one of {', '.join(PLOT_KINDS)} or a column name{hint}",
                )
            ]
        )
    for name, option in ((x, "--x"), (y, "--y")):
        if name is not None:
            _numeric(d, name, option)  # an unknown or text column is named by its option
    groups = _groups(d, color)
    if kind == "modes":
        return (
            _modes_1d(d, x, modes, groups, title) if y is None else _modes_2d(d, x, y, modes, title)
        )
    if kind == "control":
        return _control(d, x, y, groups, title)
    if kind == "feasible":
        return _feasible(d, x, y, lims, groups, title)
    return _column_plot(d, x, y, kind, groups, title)


def sweep_plot(
    results: str | Path,
    *,
    x: str,
    y: str | None = None,
    kind: str = "modes",
    modes: tuple[str, ...] = ("pitch", "roll"),
    color: str | None = None,
    limits: list[str] | None = None,
    where: list[str] | None = None,
    out: str | Path | None = None,
    fmt: str = "png",
    title: str | None = None,
    units: str | None = None,
) -> list[Path]:
    """Draw a picture of sweep results and write it.

    Parameters
    ----------
    results : str or pathlib.Path
        A results file of ``hoverlta sweep`` (.parquet or .csv).
    x, y : str
        Columns (usually parameters) on the axes; with ``y`` the figure is a map.
    kind : str
        ``"modes"``, ``"control"``, ``"feasible"`` or a column name.
    modes : tuple of str
        Oscillatory mode slots for ``"modes"``: ``"pitch"``, ``"roll"``.
    color : str, optional
        Column whose values give separate curves (1-D plots).
    limits : list of str
        Requirements for ``"feasible"``, e.g. ``"pitch_damping_ratio>=0.05"``.
    where : list of str
        Selections applied first, same syntax (``"Z_B==24 ft"``, ``"payload==5000 lbf"``).
    out : str or pathlib.Path, optional
        Output file; default next to ``results``.
    fmt : {"png", "svg"}
    title : str, optional
    units : {"si", "us"}, optional
        Display units; default the base vehicle's (stored in the results).

    Returns
    -------
    list of pathlib.Path

    Raises
    ------
    InputError
        Unknown columns, bad limits, nothing to plot.
    """
    path = Path(results)
    fig = sweep_figure(
        path,
        x=x,
        y=y,
        kind=kind,
        modes=modes,
        color=color,
        limits=limits,
        where=where,
        title=title,
        units=units,
    )
    target = Path(out) if out is not None else _default_out(path, kind, x, y, fmt)
    if target.suffix.lower() not in (".png", ".svg"):
        target = target.with_suffix("." + fmt)
    if not target.parent.is_dir():
        raise InputError([FieldProblem("--out", f"no such directory {target.parent}")])
    return write_figure(fig, target)
