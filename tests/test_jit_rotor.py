"""The rotor's loop kernels: the hover trim (Newton per rotor) and the table lookup.

Both modes of :func:`hoverlta.core.jit.run_kernel` give the same bits
(``HOVERLTA_JIT=never`` against ``always``); the Newton trim against the numpy
quadrature of :class:`hoverlta.core.rotor.bemt.AnnularBlade` (its root satisfies
the thrust equation to rounding, its coefficients are the model's there) and
against the bracketed root finder; the table at its own nodes against the direct trim.
"""

import numpy as np
import pytest

from hoverlta.core.rotor.annular_trim import annular_hover_trim
from hoverlta.core.rotor.coefficients import (
    COLLECTIVE_LIMITS,
    QUANTITIES,
    coefficients_at,
    direct_trim,
    uniform_hover_coefficients,
)
from hoverlta.core.rotor.hover import hover_coefficients
from hoverlta.core.rotor.table import BladeKey, RotorTable, rotor_table
from hoverlta.core.rotor.trim import collective_for_thrust_coefficient

DEG = np.pi / 180.0
TABLE = dict(twist_table_x=np.array([0.0, 0.3, 0.7, 1.0]),
             twist_table=np.array([0.2, 0.12, 0.05, 0.0]))  # fmt: skip
BLADES = {
    "hyperbolic": dict(solidity=0.089, lift_slope=5.73, twist_law="hyperbolic", twist=6.5 * DEG),
    "untwisted": dict(solidity=0.05, lift_slope=6.0, twist_law="hyperbolic", twist=0.0),
    "linear": dict(solidity=0.089, lift_slope=5.73, twist_law="linear", twist=-10.0 * DEG),
    "tabulated": dict(solidity=0.1, lift_slope=5.7, twist_law="tabulated", twist=None, **TABLE),
}


def _blade(name: str, n: int) -> dict:
    """The blade's keywords for ``n`` rotors (a tabulated twist's table per rotor)."""
    blade = dict(BLADES[name])
    if name == "tabulated":
        blade["twist_table"] = np.tile(blade["twist_table"], (n, 1))
    return blade


def _twist(blade: dict) -> dict:
    return {k: blade.get(k) for k in ("twist_law", "twist", "twist_table_x", "twist_table")}


def _rows(blade: dict, rows: np.ndarray) -> dict:
    """The blade of the rotors ``rows`` (a mask)."""
    if np.ndim(blade.get("twist_table")) == 2:
        return {**blade, "twist_table": blade["twist_table"][rows]}
    return blade


def _targets(rng, blade: dict, n: int) -> np.ndarray:
    """Thrust coefficients over the reachable range, zero, tiny and unreachable ones [-]."""
    one = {**blade, "twist_table": TABLE["twist_table"]} if "twist_table_x" in blade else blade
    lo, hi = (
        float(coefficients_at(np.asarray(t), model="annular", **one)["C_T"])
        for t in COLLECTIVE_LIMITS
    )
    c = rng.uniform(1.05 * lo, 1.05 * hi, n)
    c[:6] = (0.0, 1e-9, -1e-9, lo, hi, 2 * hi)
    c[6:9] = c[9]  # repeated rotors (copied by the kernel)
    return c


def _both_modes(monkeypatch, fn):
    out = {}
    for mode in ("never", "always"):
        monkeypatch.setenv("HOVERLTA_JIT", mode)
        out[mode] = fn()
    return out["never"], out["always"]


@pytest.mark.parametrize("name", BLADES)
def test_direct_trim_same_bits_in_python_and_compiled(monkeypatch, rng, name):
    blade = BLADES[name]  # one blade for all rotors (a twist table of one row)
    c = _targets(rng, blade, 40)
    (py, py_in), (jit, jit_in) = _both_modes(
        monkeypatch, lambda: direct_trim(c, model="annular", **blade)
    )
    assert np.array_equal(py_in, jit_in) and not py_in[5] and py_in[:5].all()
    for q in QUANTITIES:
        assert np.array_equal(py[q], jit[q]), q


@pytest.mark.parametrize("name", BLADES)
def test_newton_root_satisfies_the_thrust_equation(rng, name):
    """The kernel against the numpy quadrature (AnnularBlade) and the bracketed root finder."""
    blade = _blade(name, 60)
    c = _targets(rng, blade, 60)
    vals, inside = direct_trim(c, model="annular", **blade)
    theta = vals["theta0"][inside]
    model = coefficients_at(theta, model="annular", **_rows(blade, inside))  # AnnularBlade
    for q in QUANTITIES[1:]:
        err = np.abs(vals[q][inside] - model[q])
        assert np.all(err <= 1e-14 * np.max(np.abs(model[q]))), (q, np.max(err))
    bracketed = collective_for_thrust_coefficient(
        c[inside],
        model="annular",
        collective_limits=COLLECTIVE_LIMITS,
        xtol=1e-14,
        **_rows(blade, inside),
    )
    assert np.max(np.abs(theta - bracketed)) <= 1e-12
    # where Newton converged (all but the sqrt branch of the untwisted blade at zero thrust)
    # the residual is rounding: C_T(theta0) of the numpy quadrature is the target
    guess = uniform_hover_coefficients(c, blade["solidity"], blade["lift_slope"], **_twist(blade))
    rows, done = annular_hover_trim(
        c, **blade, guess=guess["theta0"], collective_limits=COLLECTIVE_LIMITS
    )
    assert np.count_nonzero(done) >= 0.9 * c.size and not done[5]
    at = coefficients_at(rows[0][done], model="annular", **_rows(blade, done))
    residual = at["C_T"] - c[done]
    print(name, np.max(np.abs(residual)) / np.max(np.abs(c)))
    assert np.max(np.abs(residual)) <= 1e-15 * np.max(np.abs(c))


def test_a_rotor_trims_alike_alone_and_in_a_batch(rng):
    """Each rotor is trimmed on its own: a batch (with repeats, copied) equals rotor by rotor."""
    blade = BLADES["linear"]
    c = _targets(rng, blade, 12)
    vals, inside = direct_trim(c, model="annular", **blade)
    for i in range(c.size):
        one, one_in = direct_trim(c[i : i + 1], model="annular", **blade)
        assert one_in[0] == inside[i]
        for q in QUANTITIES:
            assert one[q][0] == vals[q][i], (i, q)


KEY = BladeKey(0.089, 5.73, "hyperbolic", 6.5 * DEG)


def test_table_lookup_same_bits_in_python_and_compiled(monkeypatch, rng):
    table = rotor_table(KEY)
    span = table.c_max - table.c_min
    c = rng.uniform(table.c_min - 0.05 * span, table.c_max + 0.05 * span, 700)
    c[:3] = (table.c_min, table.c_max, 0.0)
    (py, py_in), (jit, jit_in) = _both_modes(monkeypatch, lambda: table.lookup(c))
    assert np.array_equal(py_in, jit_in) and np.array_equal(py_in, table.in_range(c))
    for q in QUANTITIES:
        assert np.array_equal(py[q], jit[q]), q
    # out of range: the values at the middle of the range
    mid = table.coefficients(np.array([0.5 * (table.c_min + table.c_max)]))
    assert np.all(py["theta0"][~py_in] == mid["theta0"][0])


def test_table_queries_in_bad_cells_are_computed_directly(rng):
    """A cell that failed verification is not interpolated: its queries are trimmed directly."""
    table = RotorTable(KEY, nodes=1024)
    c = rng.uniform(table.c_min, table.c_max, 50)
    interpolated = table.coefficients(c)
    _, _, cell, _ = table._interpolate(c)
    table._bad[cell[::2]] = True  # as if those cells had failed
    mixed, inside = table.lookup(c)
    truth, _ = direct_trim(c, model="annular", **KEY.blade())
    bad = table._bad[cell]
    assert inside.all() and bad.sum() >= 25
    for q in QUANTITIES:
        assert np.array_equal(mixed[q][bad], truth[q][bad]), q
        assert np.array_equal(mixed[q][~bad], interpolated[q][~bad]), q


def test_table_at_its_nodes_equals_the_direct_trim():
    """At the C_T of the table's nodes the interpolant is the node value: the direct trim."""
    table = rotor_table(KEY)
    seg = table._seg  # per segment: anchor, 1 / length, cells, first cell
    nodes = np.concatenate([a + (np.arange(int(m) + 1) / m) ** 2 / inv for a, inv, m, _ in seg])
    nodes = nodes[table.in_range(nodes)]
    est = table.coefficients(nodes)
    truth, inside = direct_trim(nodes, model="annular", **KEY.blade())
    assert inside.all()
    for q in QUANTITIES:
        err = np.abs(est[q] - truth[q])
        assert np.all(err <= 1e-11 * np.abs(truth[q]) + 1e-12 * np.max(np.abs(truth[q]))), q


def test_sweep_hover_coefficients_same_bits_in_both_modes(monkeypatch, rng):
    """The sweep's entry (table for one blade, direct trim for another) in both modes."""
    n = 600
    c = rng.uniform(-0.002, 0.012, (2, n))
    solidity = np.array([[0.089], [0.1]])
    args = dict(model="annular", solidity=solidity, lift_slope=5.73, twist_law="hyperbolic",
                twist=6.5 * DEG, tables={KEY})  # fmt: skip
    sel = np.ones((2, n), dtype=bool)
    (py, py_ok), (jit, jit_ok) = _both_modes(
        monkeypatch, lambda: hover_coefficients(c, sel, **args)
    )
    assert np.array_equal(py_ok, jit_ok)
    for q in QUANTITIES:
        assert np.array_equal(py[q], jit[q]), q
