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

Axes carry the column units from the file (angles shown in degrees), every
figure has a title and a legend or colour bar, and files are written
atomically (:func:`hoverlta.plotting.style.write_figure`).
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv
import pyarrow.parquet as pq
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.patches import Patch

from hoverlta.model.errors import FieldProblem, InputError
from hoverlta.plotting.style import new_figure as _new_figure
from hoverlta.plotting.style import write_figure

__all__ = ["PLOT_KINDS", "Limit", "parse_limit", "sweep_plot"]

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

_PRETTY_UNIT = {
    "m/s^2/rad": "m/s² per deg",
    "rad/s^2/rad": "deg/s² per deg",
    "rad": "deg",
    "m/s^2": "m/s²",
    "kg m^2": "kg m²",
    "1/s^2": "1/s²",
}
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


class Limit:
    """A requirement ``column OP value`` on sweep results (SI value)."""

    def __init__(self, column: str, op: str, value: float, text: str):
        self.column, self.op, self.value, self.text = column, op, value, text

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


def _to_unit(text: str, unit: str, where: str) -> float:
    try:
        return float(text)
    except ValueError:
        pass
    from hoverlta.model.units import registry

    try:
        q = registry().Quantity(text)
        target = unit.replace(" ", "*").replace("-", "") or "dimensionless"
        return float(q.to(target).magnitude)
    except Exception as exc:  # pint parse and dimensionality errors
        raise InputError(
            [FieldProblem(where, f"cannot read {text!r} as a value in {unit or 'SI'} ({exc})")]
        ) from None


def parse_limit(
    text: str, units: dict[str, str], where: str = "--limit", strings: frozenset = frozenset()
) -> Limit:
    """Parse ``"pitch_damping_ratio>=0.05"`` (a unit may follow: ``"Z_B==24 ft"``).

    Raises
    ------
    InputError
        Bad syntax or an unknown column (the message lists the columns).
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
        raise InputError(
            [
                FieldProblem(
                    where, f"no column {col!r} in the results; columns: {', '.join(sorted(units))}"
                )
            ]
        )
    if col in strings:
        if op not in ("==", "!="):
            raise InputError([FieldProblem(where, f"{col!r} is text: use == or !=")])
        return Limit(col, op, value.strip("\"'"), text.strip())
    return Limit(col, op, _to_unit(value, units[col], where), text.strip())


# --------------------------------------------------------------------------- data


class _Data:
    """Columns of a results file as float arrays (NaN for null), with units."""

    def __init__(self, path: Path):
        if not path.exists():
            raise InputError([FieldProblem("", "no such file")], str(path))
        suffix = path.suffix.lower()
        try:
            if suffix in (".parquet", ".pq"):
                self.schema = pq.read_schema(path)
                self._read = lambda cols: pq.read_table(path, columns=cols)
            elif suffix == ".csv":
                table = pacsv.read_csv(path)
                self.schema = table.schema
                self._read = lambda cols: table.select(cols)
            else:
                raise InputError([FieldProblem("", "results must be .parquet or .csv")], str(path))
        except (pa.ArrowInvalid, OSError) as exc:
            raise InputError(
                [FieldProblem("", f"cannot read the results ({exc})")], str(path)
            ) from None
        self.units = {}
        self.strings = frozenset(f.name for f in self.schema if pa.types.is_string(f.type))
        for f in self.schema:
            meta = f.metadata or {}
            self.units[f.name] = meta.get(b"unit", b"").decode()
        meta = self.schema.metadata or {}
        self.sweep = json.loads(meta.get(b"hoverlta.sweep", b"{}").decode() or "{}")
        self._cache: dict[str, np.ndarray] = {}
        self.rows = None

    def column(self, name: str, where: str = "--x") -> np.ndarray:
        if name not in self.units:
            raise InputError(
                [
                    FieldProblem(
                        where,
                        f"no column {name!r} in the results; columns: "
                        f"{', '.join(sorted(self.units))}",
                    )
                ]
            )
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
                    )
            ok = lim.holds(v)
            keep = ok if keep is None else keep & ok
            f, unit = self.display(lim.column)
            if isinstance(lim.value, str):
                shown = lim.value
            else:
                shown = f"{lim.value * f:.4g} {unit}".strip() if lim.op == "==" else lim.text
            self.selection.append(f"{lim.column} = {shown}" if lim.op == "==" else shown)
        if keep is not None:
            self.rows = np.flatnonzero(keep)
            if self.rows.size == 0:
                raise InputError([FieldProblem("--where", "no variant satisfies the selection")])

    def display(self, name: str) -> tuple[float, str]:
        """Factor from the stored SI value to the shown value, and the shown unit."""
        unit = self.units.get(name, "")
        if unit in ("rad", "m/s^2/rad"):
            return (math.pi / 180.0 if unit == "m/s^2/rad" else 180.0 / math.pi), _PRETTY_UNIT[unit]
        return 1.0, _PRETTY_UNIT.get(unit, unit)

    def label(self, name: str) -> str:
        _, unit = self.display(name)
        return f"{name} [{unit}]" if unit and unit != "-" else f"{name} [-]"


# --------------------------------------------------------------------------- helpers


def _numeric(d: _Data, name: str, where: str) -> np.ndarray:
    v = d.column(name, where)
    if v.dtype == object:
        raise InputError([FieldProblem(where, f"column {name!r} is not numeric")])
    f, _ = d.display(name)
    return v * f


def _groups(d: _Data, color: str | None):
    """(label, row mask) per curve: one per value of ``color``, or all rows."""
    if color is None:
        return [(None, slice(None))]
    v = d.column(color, "--color")
    f, unit = d.display(color) if v.dtype != object else (1.0, "")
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
    out = []
    for val in values:
        text = val if v.dtype == object else f"{val * f:.4g} {unit}".strip()
        out.append((f"{color} = {text}", v == val))
    return out


def _isnull(v):
    return np.array([x is None for x in v]) if v.dtype == object else ~np.isfinite(v)


def _curve(ax, x, v, label, color, marker=None):
    """A line through the values; where one x has several values (other parameters, random
    draws) the points, their median and the 10-90 % band."""
    ok = np.isfinite(x) & np.isfinite(v)
    x, v = x[ok], v[ok]
    if x.size == 0:
        return False
    ux, inv = np.unique(x, return_inverse=True)
    if ux.size == x.size:  # one value per x: a curve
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


def _map(fig, ax, x, y, v, label, cmap="viridis", norm=None):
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
    null = ~np.isfinite(v)
    if np.any(null) and g is None:
        ax.scatter(x[null], y[null], s=6, color="0.8", lw=0, label="undefined")
    return im


def _title(d: _Data, what: str, title: str | None) -> str:
    if title:
        return title
    name = d.sweep.get("name", "sweep")
    where = getattr(d, "selection", [])
    return f"{name}: {what}" + (f"\n({', '.join(where)})" if where else "")


def _default_out(results: Path, kind: str, x: str, y: str | None, fmt: str) -> Path:
    tag = "-".join(t.replace(".", "_") for t in (kind, x, y) if t)
    return results.with_name(f"{results.stem}-{tag}.{fmt}")


# --------------------------------------------------------------------------- figures


def _modes_1d(d, x, modes, groups, title):
    fig = new_figure(5.0 * len(modes) + 1.0, 6.4)
    axes = np.atleast_2d(fig.subplots(2, len(modes), sharex=True, squeeze=False))
    xs = _numeric(d, x, "--x")
    drew = False
    for mi, mode in enumerate(modes):
        ax_z, ax_t = axes[0, mi], axes[1, mi]
        z = d.column(f"{mode}_damping_ratio", "--mode")
        t = d.column(f"{mode}_period", "--mode")
        for gi, (glabel, rows) in enumerate(groups):
            color = _EXTRA[gi % len(_EXTRA)]
            drew |= _curve(ax_z, xs[rows], z[rows], glabel, color)
            _curve(ax_t, xs[rows], t[rows], glabel, color)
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
            _map(fig, ax, xs, ys, v, f"[{d.display(col)[1]}]")
            ax.set_title(f"{what}\n{col}", fontsize=8)
            ax.set_xlabel(d.label(x))
            ax.set_ylabel(d.label(y))
        axes[-1].axis("off")
        fig.suptitle(_title(d, "control power", title), fontsize=11)
        return fig
    fig = new_figure(8.0, 10.5)
    axes = fig.subplots(len(CONTROL_PANELS), 1, sharex=True)
    xs = _numeric(d, x, "--x")
    for ax, (col, what) in zip(axes, CONTROL_PANELS, strict=True):
        v = _numeric(d, col, "--kind")
        if col == "thrust_margin":
            v = v / 1000.0
        for gi, (glabel, rows) in enumerate(groups):
            _curve(ax, xs[rows], v[rows], glabel or what, _EXTRA[gi % len(_EXTRA)])
        unit = "kN" if col == "thrust_margin" else d.display(col)[1]
        ax.set_ylabel(f"[{unit}]", fontsize=9)
        ax.set_title(f"{what}: {col}", fontsize=9, loc="left")
        ax.grid(True, alpha=0.3)
        if col == "thrust_margin":
            ax.axhline(0.0, color="0.3", lw=0.8)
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
    labels = ["meets all limits"] + [f"misses {lim.text}" for lim in limits]
    labels.append("cannot hover (untrimmable or invalid)")
    return cat, labels


def _feasible(d, x, y, limits, groups, title):
    if not limits:
        raise InputError([FieldProblem("--limit", "the feasible plot needs at least one limit")])
    cat, labels = _status(d, limits)
    xs = _numeric(d, x, "--x")
    what = "feasible region for " + ", ".join(lim.text for lim in limits)
    if y is None:
        what = "share of variants meeting " + ", ".join(lim.text for lim in limits)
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
            ax.legend(handles=handles, fontsize=8, loc="best", framealpha=0.9)
        ax.set_xlabel(d.label(x))
        ax.set_ylabel(d.label(y))
        ax.set_title(_title(d, what, title), fontsize=10)
        return fig
    fig = new_figure(7.5, 4.6)
    ax = fig.subplots()
    for gi, (glabel, rows) in enumerate(groups):
        ok = (cat[rows] == 0).astype(float)
        xr = xs[rows]
        ux, inv = np.unique(xr, return_inverse=True)
        if ux.size == xr.size and ux.size > 60:  # random x: bin it
            edges = np.linspace(xr.min(), xr.max(), 31)
            inv = np.clip(np.searchsorted(edges, xr, side="right") - 1, 0, 29)
            ux = 0.5 * (edges[:-1] + edges[1:])
        frac = np.bincount(inv, weights=ok, minlength=ux.size)
        cnt = np.bincount(inv, minlength=ux.size)
        has = cnt > 0
        ax.plot(
            ux[has],
            frac[has] / cnt[has],
            color=_EXTRA[gi % len(_EXTRA)],
            lw=1.8,
            marker="o",
            ms=3,
            label=glabel or "all variants",
        )
    ax.set_ylim(-0.03, 1.03)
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
        ax.set_xlabel(d.label(x))
        ax.set_ylabel(d.label(y))
    else:
        fig = new_figure(7.5, 4.6)
        ax = fig.subplots()
        xs = _numeric(d, x, "--x")
        for gi, (glabel, rows) in enumerate(groups):
            _curve(ax, xs[rows], v[rows], glabel or col, _EXTRA[gi % len(_EXTRA)])
        ax.set_xlabel(d.label(x))
        ax.set_ylabel(d.label(col))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    ax.set_title(_title(d, col, title), fontsize=10)
    return fig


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
        Selections applied first, same syntax (``"Z_B==24 ft"``).
    out : str or pathlib.Path, optional
        Output file; default next to ``results``.
    fmt : {"png", "svg"}
    title : str, optional

    Returns
    -------
    list of pathlib.Path

    Raises
    ------
    InputError
        Unknown columns, bad limits, nothing to plot.
    """
    path = Path(results)
    d = _Data(path)
    d.select([parse_limit(w, d.units, "--where", d.strings) for w in (where or [])])
    lims = [parse_limit(t, d.units, "--limit", d.strings) for t in (limits or [])]
    for m in modes:
        if m not in ("pitch", "roll"):
            raise InputError([FieldProblem("--mode", f"{m!r}: use pitch or roll")])
    groups = _groups(d, color)
    if kind == "modes":
        fig = (
            _modes_1d(d, x, modes, groups, title) if y is None else _modes_2d(d, x, y, modes, title)
        )
    elif kind == "control":
        fig = _control(d, x, y, groups, title)
    elif kind == "feasible":
        fig = _feasible(d, x, y, lims, groups, title)
    elif kind in d.units:
        fig = _column_plot(d, x, y, kind, groups, title)
    else:
        raise InputError(
            [FieldProblem("--kind", f"must be one of {', '.join(PLOT_KINDS)} or a column name")]
        )
    target = Path(out) if out is not None else _default_out(path, kind, x, y, fmt)
    if target.suffix.lower() not in (".png", ".svg"):
        target = target.with_suffix("." + fmt)
    return write_figure(fig, target)
