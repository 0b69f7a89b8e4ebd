"""Reading a sweep results file for pictures: columns, their units and kinds, selections.

A results file of ``hoverlta sweep`` (Parquet, or CSV with its sidecar
``<file>.units.json``) is read column by column as float arrays (NaN for null);
the kind of quantity of each column comes from the file's metadata, or, for
older files, from the column's name. ``--where`` selections keep a subset of the
variants.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv
import pyarrow.parquet as pq

from hoverlta.model.display import UNIT_SYSTEMS
from hoverlta.model.errors import FieldProblem, InputError
from hoverlta.sweeps.columns import UNIT_KIND, column_kind, kind_unit
from hoverlta.sweeps.display_units import (
    display_unit_of,
    format_value,
    pretty_unit,
    valid_kind,
)
from hoverlta.sweeps.limits import EQUAL_ATOL, EQUAL_RTOL, Limit, no_column_error, parse_limit
from hoverlta.sweeps.store import read_units_sidecar

__all__ = ["SweepResults", "numeric_column"]


def _bundled_display_units(sweep: dict) -> str | None:
    """Display units of a sweep's bundled base vehicles (files without the metadata)."""
    from hoverlta.model.catalogue import BUNDLED
    from hoverlta.model.loader import load_vehicle

    names = sweep.get("base") or []
    if not names or not all(isinstance(n, str) and n in BUNDLED for n in names):
        return None
    try:
        return load_vehicle(names[0]).display_units
    except Exception:  # pragma: no cover - a bundled vehicle always loads
        return None


class SweepResults:
    """Columns of a results file as float arrays (NaN for null), with units and kinds.

    Parameters
    ----------
    path : pathlib.Path
        A results file of ``hoverlta sweep`` (.parquet, .pq or .csv).
    units : {"si", "us"}, optional
        Display units; default those stored in the file, else the bundled base
        vehicle's, else SI.

    Attributes
    ----------
    units, kinds : dict of str to str
        Column -> SI unit (``""`` if not known), column -> kind of quantity (None if not).
    strings : frozenset of str
        Text columns.
    sweep : dict
        The sweep definition stored with the results (empty if none).
    parameters : tuple of str
        The sweep's parameter columns.
    system : {"si", "us"}
        Display units.
    rows, selection : numpy.ndarray of int or None, list of str
        Rows kept by :meth:`select` (None: all), and the selections as shown in titles.
    notes : list of str
        What :meth:`select` took for a value not present (the nearest value used).

    Raises
    ------
    InputError
        No such file, not a results file.
    """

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
            kind = valid_kind(meta.get("kind")) or valid_kind(column_kind(f.name))
            if kind is None and "unit" in meta:
                kind = valid_kind(UNIT_KIND.get(meta["unit"]))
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
        self.notes: list[str] = []

    def limit(self, text: str, where: str) -> Limit:
        """A requirement on these results (:func:`~hoverlta.sweeps.limits.parse_limit`).

        Parameters
        ----------
        text : str
            ``COLUMN OP VALUE``.
        where : str
            The option, for messages.

        Returns
        -------
        Limit
        """
        return parse_limit(text, self.units, where, self.strings, self.kinds, self.parameters)

    def column(self, name: str, where: str = "--x") -> np.ndarray:
        """A column's stored values, of the selected rows.

        Parameters
        ----------
        name : str
            Column name.
        where : str
            The option, for the message about an unknown column.

        Returns
        -------
        numpy.ndarray
            Floats [SI unit of the column] with NaN for null (flags as 0.0/1.0), or
            objects for text columns.
        """
        if name not in self.units:
            raise no_column_error(name, self.units, self.parameters, where)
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
        """Keep the variants meeting every selection; ``==`` on a number takes a value present.

        ``COLUMN==VALUE`` on a numeric column matches the value present that equals
        ``VALUE`` to rounding (:data:`~hoverlta.sweeps.limits.EQUAL_RTOL`), or the
        nearest value present if it is within a tenth of the spacing of the values
        around it (then :attr:`notes` says which value was used, and so does the
        title); a value farther from every value present is refused, naming the
        nearest values.

        Parameters
        ----------
        limits : list of Limit
            The ``--where`` requirements.

        Raises
        ------
        InputError
            No variant meets them, a number off the values present, or a text value
            that no variant has.
        """
        keep = None
        self.selection = []
        self.notes: list[str] = []
        for lim in limits:
            v = self.column(lim.column, "--where")
            if lim.op == "==" and v.dtype != object and not isinstance(lim.value, str):
                lim = self._on_the_values(lim, v)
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

    def _on_the_values(self, lim: Limit, v: np.ndarray) -> Limit:
        """``lim`` (``==`` on a number) moved onto the value present it means, or refused."""
        values = np.unique(v[np.isfinite(v)])
        if values.size == 0:
            return lim
        x = float(lim.value)
        k = int(np.searchsorted(values, x))
        below = float(values[k - 1]) if k > 0 else None
        above = float(values[k]) if k < values.size else None
        nearest = min((c for c in (below, above) if c is not None), key=lambda c: abs(c - x))
        off = abs(nearest - x)
        moved = Limit(lim.column, "==", nearest, lim.text, lim.kind)
        if off <= EQUAL_RTOL * max(abs(nearest), abs(x)) + EQUAL_ATOL:
            return moved
        if values.size > 1:  # the spacing around x (beyond the ends: the end's spacing)
            if below is not None and above is not None:
                spacing = above - below
            elif below is None:
                spacing = float(values[1] - values[0])
            else:
                spacing = float(values[-1] - values[-2])
            if off <= 0.1 * spacing:
                self.notes.append(f"--where {lim.text}: no variant has exactly that; using the "
                                  f"nearest value, {lim.column} = "
                                  f"{self.value_text(lim.column, nearest)}")  # fmt: skip
                return moved

        def shown(value: float) -> str:
            return self.value_text(lim.column, value)

        span = f"{lim.column} takes {values.size:,} values from {shown(values[0])} to "
        span += f"{shown(values[-1])}"
        if values.size == 1:
            where = f"its only value is {shown(values[0])}"
        elif below is None:
            where = f"it is below every value ({span})"
        elif above is None:
            where = f"it is above every value ({span})"
        else:
            where = f"the nearest values are {shown(below)} and {shown(above)} ({span})"
        hint = "; for a range, use >= and <=" if values.size > 100 else ""
        raise InputError([FieldProblem("--where", f"{lim.text}: no variant has {lim.column} = "
                                       f"{shown(x)}: {where}{hint}")])  # fmt: skip

    def display(self, name: str) -> tuple[float, str]:
        """Factor from the stored SI value to the shown value, and the shown unit (pretty).

        Parameters
        ----------
        name : str
            Column name.

        Returns
        -------
        tuple of (float, str)
            ``shown = stored * factor`` [shown unit per SI unit], and the unit for labels.
        """
        f, unit = display_unit_of(self.kinds.get(name), self.system)
        return f, pretty_unit(unit)

    def value_text(self, name: str, value) -> str:
        """A stored value as shown in a legend or title: ``"6.5 deg"``, ``"5000 lbf"``.

        Parameters
        ----------
        name : str
            Column name.
        value : float or str
            Stored value [SI unit of the column], or text.

        Returns
        -------
        str
        """
        if isinstance(value, str):
            return value
        f, unit = display_unit_of(self.kinds.get(name), self.system)
        return format_value(value * f, unit)

    def scattered(self, name: str) -> bool:
        """Whether ``name`` takes random values (no curve through it; points and medians).

        A random parameter of the sweep, any column but the grid parameters when the
        sweep has random parameters, or, in files without the sweep definition, a
        parameter column whose values form no linear or geometric grid.

        Parameters
        ----------
        name : str
            Column name.

        Returns
        -------
        bool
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
        """An axis label: ``"payload [lbf]"``, ``"pitch_damping_ratio [-]"``, ``"x [SI]"``.

        Parameters
        ----------
        name : str
            Column name.

        Returns
        -------
        str
        """
        _, unit = self.display(name)
        return f"{name} [{unit}]" if unit else name


def numeric_column(d: SweepResults, name: str, where: str) -> np.ndarray:
    """A numeric column of the selected rows in display units.

    Parameters
    ----------
    d : SweepResults
    name : str
        Column name.
    where : str
        The option, for messages.

    Returns
    -------
    numpy.ndarray of float
        The values [display unit of the column, :meth:`SweepResults.display`].

    Raises
    ------
    InputError
        An unknown or a text column.
    """
    v = d.column(name, where)
    if v.dtype == object:
        raise InputError([FieldProblem(where, f"column {name!r} is not numeric")])
    f, _ = d.display(name)
    return v * f
