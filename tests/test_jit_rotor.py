"""The rotor's loop kernels: the annulus quadrature, the hover trim and the table lookup.

Both modes of :func:`hoverlta.core.jit.run_kernel` give the same bits
(``HOVERLTA_JIT=never`` against ``always``). The quadrature
(:func:`hoverlta.core.rotor.bemt.annulus_integrals`, evaluated over a batch by
:class:`~hoverlta.core.rotor.bemt.AnnularBlade`) against scipy's adaptive quadrature
of the per-annulus model written independently (quadratic formula, complex-step
derivatives) and against the closed form of the hyperbolic blade; the Newton trim
against that quadrature (the same function: the same bits at its root) and the
bracketed root finder; the table at its own nodes against the direct trim, and out
of range like it.
"""

import cmath

import numpy as np
import pytest
from scipy.integrate import quad

from hoverlta.core.rotor.annular import annular_hyperbolic_thrust_coefficient
from hoverlta.core.rotor.annular_trim import annular_hover_trim
from hoverlta.core.rotor.bemt import annular_rotor
from hoverlta.core.rotor.coefficients import (
    COLLECTIVE_LIMITS,
    QUANTITIES,
    coefficients_at,
    direct_trim,
    uniform_hover_coefficients,
)
from hoverlta.core.rotor.hover import hover_coefficients
from hoverlta.core.rotor.models import thrust_coefficient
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
    """The trim kernel against the quadrature (AnnularBlade) and the bracketed root finder."""
    blade = _blade(name, 60)
    c = _targets(rng, blade, 60)
    vals, inside = direct_trim(c, model="annular", **blade)
    theta = vals["theta0"][inside]
    model = coefficients_at(theta, model="annular", **_rows(blade, inside))  # AnnularBlade
    for q in QUANTITIES[1:]:  # one quadrature (annulus_integrals): the same bits
        assert np.array_equal(vals[q][inside], model[q]), q
    bracketed = collective_for_thrust_coefficient(
        c[inside],
        model="annular",
        collective_limits=COLLECTIVE_LIMITS,
        xtol=1e-14,
        **_rows(blade, inside),
    )
    assert np.max(np.abs(theta - bracketed)) <= 1e-12
    # where Newton converged (all but the sqrt branch of the untwisted blade at zero thrust)
    # the residual is rounding: C_T(theta0) of the quadrature is the target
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
    # out of range: 0, as the direct trim
    direct, direct_in = direct_trim(c, model="annular", **KEY.blade())
    assert np.array_equal(direct_in, py_in) and np.count_nonzero(~py_in) >= 20
    for q in QUANTITIES:
        assert np.all(py[q][~py_in] == 0.0) and np.array_equal(direct[q][~py_in], py[q][~py_in])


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


# ---- the annulus quadrature (AnnularBlade, any shaft inflow, root cut-out and batch shape)

SIGMA, LIFT = 0.089, 5.73
K = SIGMA * LIFT / 8.0
FIELDS = ("C_T", "C_Q", "C_T_theta0", "C_T_wbar", "C_Q_theta0", "C_Q_wbar", "lambda_mean")
LAWS = {
    "linear": dict(twist_law="linear", twist=-0.2),
    "hyperbolic": dict(twist_law="hyperbolic", twist=6.5 * DEG),
    "untwisted": dict(twist_law="linear", twist=0.0),
    "tabulated": dict(twist_law="tabulated", twist=None, **TABLE),
}


@pytest.mark.parametrize("name", LAWS)
def test_blade_same_bits_in_python_and_compiled(monkeypatch, rng, name):
    """A broadcast batch (collective x shaft inflow x root cut-out) with edge values, both modes;
    each element equals its own evaluation (the batch is a loop over rotors), and the thrust
    alone (the bracketed root finder's residual) equals the full evaluation's."""
    theta0 = rng.uniform(-0.4, 0.4, (12, 1, 1))
    theta0[:4, 0, 0] = (0.0, -0.0, 0.2, 1e-300)  # 0.2: linear twist's zero at the tip
    wbar = np.array([0.0, -0.0, 0.45 * K, -0.9 * K])[None, :, None]
    x0 = np.array([0.0, 0.2, 0.999])
    law = dict(LAWS[name])
    if name == "tabulated":  # a table per collective
        law["twist_table"] = TABLE["twist_table"] * rng.uniform(-1.5, 1.5, (12, 1, 1, 1))
    kw = dict(solidity=SIGMA, lift_slope=LIFT, wbar=wbar, root_cutout=x0, **law)
    py, jit = _both_modes(monkeypatch, lambda: annular_rotor(theta0, **kw))
    assert py.C_T.shape == (12, 4, 3)
    for f in FIELDS:
        assert np.array_equal(getattr(py, f), getattr(jit, f)), f
    # the root finder's thrust alone: the same bits
    for c_t in _both_modes(monkeypatch, lambda: thrust_coefficient(theta0, model="annular", **kw)):
        assert np.array_equal(c_t, py.C_T)
    monkeypatch.setenv("HOVERLTA_JIT", "never")
    for i, j, m in ((0, 0, 0), (1, 1, 1), (3, 3, 2), (7, 2, 1), (11, 3, 0)):
        one = dict(kw, wbar=wbar[0, j, 0], root_cutout=x0[m])
        if name == "tabulated":
            one["twist_table"] = law["twist_table"][i, 0, 0]
        single = annular_rotor(theta0[i, 0, 0], **one)
        for f in FIELDS:
            assert getattr(single, f) == getattr(py, f)[i, j, m], (i, j, m, f)


def _reference(theta0: float, law: dict, wbar: float, x0: float, cd0: float) -> dict:
    """scipy's adaptive quadrature of the per-annulus model, written independently: the
    inflow from the quadratic formula s lambda^2 + B lambda - k phi = 0 (the code uses the
    cancellation-free form), the derivatives by complex steps in theta0 and lambda_c."""
    lc0, h = -wbar, 1e-30
    x_t, t_t = TABLE["twist_table_x"], TABLE["twist_table"]

    def phi(x, t0):
        if law["twist_law"] == "linear":
            return x * (t0 + law["twist"] * x)
        if law["twist_law"] == "hyperbolic":
            return t0 * x + law["twist"]
        return x * (t0 + np.interp(x, x_t, t_t))

    def annulus(x, t0, lc):  # dC_T/dx and dC_Qi/dx at one x (complex t0, lc allowed)
        p = phi(x, t0)
        s = 1.0 if p.real >= 0.0 else -1.0
        B = K - s * lc
        lam = s * (cmath.sqrt(B * B + 4.0 * K * s * p) - B) / 2.0
        g = 4.0 * x * s * lam * (lam - lc)
        return g, lam * g

    def integral(f):
        if law["twist_law"] == "linear":
            kinks = [-theta0 / law["twist"]] if law["twist"] else []
        elif law["twist_law"] == "hyperbolic":
            kinks = [-law["twist"] / theta0] if theta0 else []
        else:
            d = np.diff(t_t)
            kinks = [*x_t, *(x_t[:-1] - (theta0 + t_t[:-1]) / d * np.diff(x_t))]
        pts = [p for p in kinks if x0 < p < 1.0] or None
        return quad(f, x0, 1.0, points=pts, epsabs=1e-15, epsrel=1e-13, limit=400)[0]

    out = {
        "C_T": integral(lambda x: annulus(x, theta0, lc0)[0].real),
        "C_Q": integral(lambda x: annulus(x, theta0, lc0)[1].real + SIGMA * cd0 / 2.0 * x**3),
    }
    for q, i in (("C_T", 0), ("C_Q", 1)):
        out[f"{q}_theta0"] = integral(lambda x, i=i: annulus(x, theta0 + 1j * h, lc0)[i].imag / h)
        out[f"{q}_wbar"] = -integral(lambda x, i=i: annulus(x, theta0, lc0 + 1j * h)[i].imag / h)
    return out


@pytest.mark.parametrize("name", LAWS)
@pytest.mark.parametrize(
    ("theta0", "wbar", "x0"), [(0.1, 0.0, 0.0), (-0.05, 0.4 * K, 0.15), (0.16, -0.4 * K, 0.0)]
)
def test_quadrature_against_scipy_adaptive_quadrature(monkeypatch, name, theta0, wbar, x0):
    """All six outputs, compiled, against :func:`_reference` (measured: at most 6.2e-17)."""
    monkeypatch.setenv("HOVERLTA_JIT", "always")
    law = LAWS[name]
    r = annular_rotor(theta0, solidity=SIGMA, lift_slope=LIFT, wbar=wbar, root_cutout=x0,
                      profile_drag_coefficient=0.01, **law)  # fmt: skip
    ref = _reference(theta0, law, wbar, x0, 0.01)
    for f, v in ref.items():
        assert abs(float(getattr(r, f)) - v) <= 1e-15, (f, float(getattr(r, f)), v)


def test_quadrature_against_the_closed_form_of_the_hyperbolic_blade(monkeypatch, rng):
    """C_T of the hyperbolic blade in closed form (``annular.py``, Eq. 11 generalised), any
    signs, shaft inflow and root cut-out, against the quadrature compiled."""
    monkeypatch.setenv("HOVERLTA_JIT", "always")
    n = 300
    theta0, theta_h = rng.uniform(-0.4, 0.4, n), rng.uniform(-0.2, 0.2, n)
    wbar, x0 = rng.uniform(-0.5 * K, 0.5 * K, n), rng.uniform(0.0, 0.3, n)
    kw = dict(solidity=SIGMA, lift_slope=LIFT, wbar=wbar, root_cutout=x0)
    closed = annular_hyperbolic_thrust_coefficient(theta0, theta_h, **kw)
    quadrature = annular_rotor(theta0, twist_law="hyperbolic", twist=theta_h, **kw).C_T
    assert np.max(np.abs(closed - quadrature)) <= 1e-14


def test_table_and_direct_trim_agree_out_of_range():
    """Through the blade's table or directly, an unreachable rotor gets 0 and ok False."""
    table = rotor_table(KEY)
    c = np.array([[table.c_min - 1e-3, 0.5 * table.c_max, 2.0 * table.c_max, table.c_max]])
    sel = np.ones(c.shape, dtype=bool)
    args = dict(model="annular", solidity=KEY.solidity, lift_slope=KEY.lift_slope,
                twist_law=KEY.twist_law, twist=KEY.twist)  # fmt: skip
    by_table, ok_table = hover_coefficients(c, sel, tables={KEY}, **args)
    direct, ok_direct = hover_coefficients(c, sel, tables=frozenset(), **args)
    assert np.array_equal(ok_table, ok_direct) and ok_table.tolist() == [[0, 1, 0, 1]]
    for q in QUANTITIES:
        assert np.all(by_table[q][~ok_table] == 0.0) and np.all(direct[q][~ok_direct] == 0.0)
        np.testing.assert_allclose(by_table[q][ok_table], direct[q][ok_table], rtol=1e-10)


def test_inflow_ratio_solves_the_balance_in_both_modes(monkeypatch):
    """solve_inflow (the one inflow formula, also per node of the annulus quadrature): the
    balance k (phi - lambda) = |lambda| (lambda - lambda_c) holds, the derivatives equal
    central differences, and Python and compiled runs agree bit for bit."""
    from hoverlta.core.rotor.inflow import solve_inflow

    rng = np.random.default_rng(3)
    n = 4000
    phi = rng.standard_normal(n) * 0.05
    phi[:3] = (0.0, -0.0, 1e-300)
    k = rng.uniform(0.01, 0.1, n)
    lc = rng.uniform(-0.9, 0.9, n) * k
    runs = []
    for mode in ("never", "always"):
        monkeypatch.setenv("HOVERLTA_JIT", mode)
        runs.append(solve_inflow(phi, lc, k))
    for a, b in zip(*runs, strict=True):
        np.testing.assert_array_equal(a, b)
    lam, d_phi, d_lc = runs[0]
    assert np.all(np.sign(lam) == np.sign(phi))
    residual = k * (phi - lam) - np.abs(lam) * (lam - lc)
    assert np.max(np.abs(residual)) < 1e-15
    h = 1e-7
    away = np.abs(phi) > 1e-4  # the derivative in lambda_c has a kink at phi = 0
    fd_phi = (solve_inflow(phi + h, lc, k)[0] - solve_inflow(phi - h, lc, k)[0]) / (2 * h)
    fd_lc = (solve_inflow(phi, lc + h, k)[0] - solve_inflow(phi, lc - h, k)[0]) / (2 * h)
    np.testing.assert_allclose(d_phi[away], fd_phi[away], rtol=1e-6)
    np.testing.assert_allclose(d_lc[away], fd_lc[away], rtol=1e-5, atol=1e-9)


def test_direct_hover_coefficients_alike_for_all_and_some_rotors(rng):
    """hover_coefficients without tables: a batch with every rotor selected (one call on views)
    gives each rotor the bits it gets when only some are selected (index arrays), in any
    order of a blade parameter per rotor; the unselected get 0 and ok."""
    c = rng.uniform(0.001, 0.012, (3, 5))
    solidity = rng.uniform(0.06, 0.1, (3, 1))
    twist = np.broadcast_to(np.array([6.5, 4.0, 8.0])[:, None] * DEG, (3, 5))
    args = dict(model="annular", solidity=solidity, lift_slope=5.73, twist_law="hyperbolic",
                twist=twist)  # fmt: skip
    every, ok_every = hover_coefficients(c, np.ones(c.shape, dtype=bool), **args)
    some = rng.uniform(size=c.shape) < 0.5
    part, ok_part = hover_coefficients(c, some, **args)
    assert ok_every.all() and ok_part.all()
    for q in QUANTITIES:
        assert np.array_equal(part[q][some], every[q][some]), q
        assert np.all(part[q][~some] == 0.0), q
    alone = direct_trim(c[1, 2:3], model="annular", solidity=solidity[1, 0], lift_slope=5.73,
                        twist_law="hyperbolic", twist=twist[1, 2])  # fmt: skip
    for q in QUANTITIES:
        assert alone[0][q][0] == every[q][1, 2], q
