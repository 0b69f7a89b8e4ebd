"""Loop kernels of the modes, mixings and sweep columns: Python and compiled runs agree
bit for bit, and the kernels agree with independent methods (issue 13, speed).

The kernels: :func:`hoverlta.core.paper_modes._axis_kernel` (mode slots and codes),
:func:`hoverlta.core.mixing._table2_kernel` (the geared Table 2 mixings),
:func:`hoverlta.core.mixing._acceleration_kernel` and ``_clean_kernel`` (control
sensitivity) and :func:`hoverlta.sweeps.engine._not_finite_kernel` (overflow check).
"""

from __future__ import annotations

import numpy as np
import pytest

from hoverlta.core.hover import NOT_FINITE, evaluate
from hoverlta.core.linear_model import ACCELERATIONS
from hoverlta.core.mixing import (
    MIXINGS,
    ROUNDING_RTOL,
    accelerations,
    clean_accelerations,
    sensitivities,
    standard_mixings,
    weights_mixing,
)
from hoverlta.core.modes import participation_factors
from hoverlta.core.paper_modes import (
    AXES,
    _general_codes,
    axis_matrix,
    mode_names_of_codes,
    paper_modes,
)
from hoverlta.core.vehicle_arrays import VariantBlock
from hoverlta.model.loader import load_vehicle
from hoverlta.sweeps.engine import evaluate_sweep
from hoverlta.sweeps.variants import chunk_arrays
from kernel_modes import in_mode, same_bits

N = 700  # the tests force each mode (HOVERLTA_JIT)


def _variants(n: int = N, seed: int = 3):
    """``n`` variants of the bundled quadrotor and trirotor: payload, CB height (through
    the CG and below it: overdamped, unstable and no-spring cases) and rotor height."""
    rng = np.random.default_rng(seed)
    out = []
    for name in ("quadrotor", "trirotor"):
        m = n // 2
        z_b = rng.choice([rng.uniform(-3.0, 12.0), 0.0], size=m, p=[0.9, 0.1])
        z_b[:8] = [0.0, 0.0, 1e-12, 0.02, -0.02, 0.3, -4.0, 40.0]
        values = {
            "payload": rng.uniform(0.0, 4500.0, m),
            "Z_B": z_b,
            "rotor.z": rng.uniform(-2.0, 6.0, m),
        }
        out.append(chunk_arrays(load_vehicle(name), values, m))
    return out


@pytest.fixture(scope="module")
def batches():
    out = []
    for a in _variants():
        with np.errstate(all="ignore"):
            out.append(evaluate(VariantBlock(a, slice(0, a.size))))
    return out


def _random_derivatives(n: int, seed: int = 5) -> dict[str, np.ndarray]:
    """Derivative columns of wide range, with the special rows of the kernel: no spring
    (a second root at the origin), a repeated root, zero damping, zero coupling."""
    rng = np.random.default_rng(seed)
    d = {k: rng.normal(0.0, 1.0, n) * 10.0 ** rng.uniform(-3, 1, n)
         for k in ("Z_w", "Z_q", "M_w", "M_q", "M_theta", "L_p", "L_r", "L_phi", "N_p", "N_r",
                   "N_phi")}  # fmt: skip
    d["X_theta"] = rng.normal(0.0, 10.0, n)
    d["Y_phi"] = rng.normal(0.0, 10.0, n)
    for k in ("M_theta", "L_phi"):
        d[k][:20] = 0.0  # no spring
    for k in ("Z_q", "M_w", "L_r", "N_p", "N_phi"):
        d[k][20:40] = 0.0  # decoupled: roots of the diagonal
    d["M_q"][30:35] = d["Z_w"][30:35]  # with Z_q = M_w = 0: a repeated root
    d["L_p"][35:40] = d["N_r"][35:40]
    return d


def test_paper_modes_python_and_compiled_equal_bit_for_bit(monkeypatch, batches):
    """Every field of AxisModes, from vehicle batches and from random derivative columns
    (pairs, three real roots, roots at the origin, repeated roots, masked rows)."""
    cases = [(h.model, h.status == 0) for h in batches]
    d = _random_derivatives(N)
    ok = np.ones(N, dtype=bool)
    ok[::17] = False
    cases.append((d, ok))
    for model, ok in cases:
        py = in_mode(monkeypatch, "never", lambda: paper_modes(model, ok))  # noqa: B023
        nb = in_mode(monkeypatch, "always", lambda: paper_modes(model, ok))  # noqa: B023
        for axis in AXES:
            for field in vars(py[axis]):
                if field != "axis":
                    assert same_bits(getattr(py[axis], field), getattr(nb[axis], field)), field
        osc = py["longitudinal"].oscillatory | py["lateral"].oscillatory
        assert osc.any() and (~osc).any()  # both kinds of rows were run


def test_mode_slots_equal_numpy_eigenvalues_and_participation(batches):
    """Independent method: the slots of the kernel against numpy.linalg.eig of each 3x3
    block and the |V W| participation (core.modes.participation_factors): the pair's
    frequency and damping, the real-root slot as the root with the most heave (yaw)
    participation, and the largest real part."""
    d = _random_derivatives(N)
    for model, ok in [(h.model, h.status == 0) for h in batches] + [(d, np.ones(N, bool))]:
        modes = paper_modes(model, ok)
        for axis, am in modes.items():
            rows = np.flatnonzero(ok & ~am.general & np.all(np.isfinite(am.matrix), axis=(1, 2)))
            lam, vec = np.linalg.eig(am.matrix[rows])
            part, _ = participation_factors(lam, vec)  # [k, state, mode]
            group = AXES[axis]["group"]
            scale = np.max(np.abs(lam), axis=1) + 1e-300
            for j, k in enumerate(rows):
                z = lam[j]
                if am.oscillatory[k]:
                    pair = z[np.argmax(z.imag)]
                    assert abs(am.natural_frequency[k] - abs(pair)) <= 1e-9 * scale[j]
                    zeta = -pair.real / abs(pair)
                    assert am.damping_ratio[k] == pytest.approx(zeta, rel=1e-7, abs=1e-9)
                    assert am.period[k] == pytest.approx(2 * np.pi / pair.imag, rel=1e-7)
                    real = z[np.argmin(np.abs(z.imag))].real
                else:
                    share = part[j, group, :]
                    if np.sort(share)[-1] - np.sort(share)[-2] < 1e-6:
                        continue  # a tie: either root may be the slot
                    real = z[np.argmax(share)].real
                assert abs(am.real_eigenvalue[k] - real) <= 1e-9 * scale[j]
                assert abs(am.max_real[k] - z.real.max()) <= 1e-9 * scale[j]


def test_mode_codes_equal_the_general_eigenvector_method(batches):
    """Independent method: the kernel's mode names (residue participation) against the
    general method of LAPACK eigenvectors on the 4-state matrices, for every vehicle of
    the batches (the CB at the CG included, where the engine itself uses the latter)."""
    for h in batches:
        ok = h.status == 0
        modes = paper_modes(h.model, ok)
        derivatives = h.model.derivatives()
        for axis, am in modes.items():
            rows = np.flatnonzero(ok)
            a4 = axis_matrix(derivatives, axis, am.matrix, rows)
            ref = _general_codes(axis, a4)
            names = mode_names_of_codes(am.codes[rows], axis)
            ref_names = mode_names_of_codes(ref, axis)
            assert list(names) == list(ref_names)
        assert modes["longitudinal"].general.any()  # the CB at the CG was in the batch


def _mixing_cases(h):
    c = h.model.controls
    n = c.thrust.shape[0]
    rng = np.random.default_rng(11)
    user = {"random": rng.normal(0.0, 1.0, (n, 3)), "pitch": np.tile([0.0, 1.0, 0.0], (n, 1))}
    out = [(name, m) for name, m in h.mixings.items()]
    out += [(name, weights_mixing(w)) for name, w in user.items()]
    return c, out


def test_mixings_and_accelerations_python_and_compiled_equal(monkeypatch, batches):
    """standard_mixings, accelerations (raw and cleaned) and clean_accelerations in both
    modes, bit for bit, for every Table 2 mixing and a file's per-rotor mixings."""
    for h in batches:
        args = (h.model.controls, h.y, h.model.xi, h.active)
        py = in_mode(monkeypatch, "never", lambda: standard_mixings(*args))  # noqa: B023
        nb = in_mode(monkeypatch, "always", lambda: standard_mixings(*args))  # noqa: B023
        for name in MIXINGS:
            for field in ("collective", "longitudinal_cyclic", "lateral_cyclic", "available"):
                a, b = getattr(py[name], field), getattr(nb[name], field)
                assert (a is None and b is None) or same_bits(a, b), (name, field)
        c, cases = _mixing_cases(h)
        for name, m in cases:
            for clean in (False, True):
                a = in_mode(monkeypatch, "never", lambda: accelerations(c, m, clean))  # noqa: B023
                b = in_mode(monkeypatch, "always", lambda: accelerations(c, m, clean))  # noqa: B023
                assert a.keys() == b.keys()
                assert all(same_bits(a[k], b[k]) for k in a), name
            raw = accelerations(c, m)
            a = in_mode(monkeypatch, "never", lambda: clean_accelerations(raw))  # noqa: B023
            b = in_mode(monkeypatch, "always", lambda: clean_accelerations(raw))  # noqa: B023
            assert all(same_bits(a[k], b[k]) for k in a), name
            assert all(same_bits(a[k], x) for k, x in accelerations(c, m, clean=True).items())
        together = sensitivities(c, dict(cases))  # the columns prepared once: the same
        for name, m in cases:
            ref = accelerations(c, m, clean=True)
            assert all(same_bits(together[name][k], ref[k]) for k in ref), name


def test_accelerations_equal_the_paper_models_input_matrix(batches):
    """Independent method: the kernel's sums against ``B w`` with the 8-state input matrix
    of the paper's models (PaperModel.full, numpy matmul) and the mixing's per-rotor
    weights; the accelerations a mixing cannot produce are exactly zero there."""
    for h in batches:
        ok = np.flatnonzero(h.status == 0)[:200]
        _, b = h.model.full
        c, cases = _mixing_cases(h)
        n = c.thrust.shape[0]
        for name, m in cases:
            w = np.broadcast_to(m.per_rotor(np.broadcast_to(h.active, (n, b.shape[0]))),
                                (n, 3, b.shape[0]))  # fmt: skip
            ref = np.einsum("kaj,jk->ka", b[ok, :6, :], w[:, :, ok].reshape(3 * n, -1))
            acc = accelerations(c, m)
            scale = np.max(np.abs(ref), axis=1)
            for i, key in enumerate(ACCELERATIONS):
                got = acc[key][ok] if key in acc else np.zeros(ok.size)
                if key not in acc:
                    assert np.all(ref[:, i] == 0.0), (name, key)
                np.testing.assert_allclose(got, ref[:, i], rtol=0, atol=1e-12 * scale.max())


def test_geared_mixings_balance_and_clean_sets_only_noise_to_zero(batches):
    """Properties: the geared collective gives no pitch acceleration and the differential
    collectives no heave (to rounding), no weight exceeds 1; cleaning zeroes exactly
    the entries at or below ROUNDING_RTOL of their vehicle's largest."""
    for h in batches:
        c = h.model.controls
        for name, zero in (("geared_collective", "q_dot"),
                           ("differential_longitudinal_collective", "w_dot"),
                           ("differential_lateral_collective", "w_dot")):  # fmt: skip
            m = h.mixings[name]
            acc = accelerations(c, m)
            av = np.broadcast_to(m.available, acc[zero].shape)
            big = np.max(np.abs(np.stack(list(acc.values()))), axis=0)
            assert np.all(np.abs(acc[zero][av]) <= 1e-12 * big[av]), name
            assert np.max(np.abs(m.collective)) <= 1.0
        for m in h.mixings.values():
            raw = accelerations(c, m)
            cleaned = accelerations(c, m, clean=True)
            top = np.max(np.abs(np.stack(list(raw.values()))), axis=0)
            for k, x in raw.items():
                noise = np.abs(x) <= ROUNDING_RTOL * top
                assert np.all(cleaned[k][noise] == 0.0)
                assert same_bits(cleaned[k][~noise], x[~noise])
    nan_row = {"a": np.array([np.nan, 1.0]), "b": np.array([1e-30, 1e-30])}
    out = clean_accelerations(nan_row)
    assert out["b"][0] == 1e-30 and out["b"][1] == 0.0  # a NaN keeps its vehicle's entries


def test_engine_columns_python_and_compiled_equal(monkeypatch):
    """The sweep engine's result (every column, validity, status; coupled model and a
    file's mixings, variants that overflow) in both modes, bit for bit."""
    base = load_vehicle("quadrotor")
    rng = np.random.default_rng(2)
    n = 40
    values = {"payload": rng.uniform(0.0, 4500.0, n), "Z_B": rng.uniform(-2.0, 12.0, n),
              "I_yy": rng.uniform(5e6, 2e7, n)}  # fmt: skip
    values["Z_B"][0], values["I_yy"][0] = 1e306, 1e-300  # overflows: NOT_FINITE
    values["Z_B"][1] = 0.0
    mixings = {"pitch": np.tile([0.0, 1.0, 0.0], (4, 1)), "yaw": rng.normal(0.0, 1.0, (4, 3))}
    for coupled in (False, True):

        def run():
            return evaluate_sweep(chunk_arrays(base, values, n), mixings=mixings,
                                  coupled=coupled)  # noqa: B023  # fmt: skip

        py = in_mode(monkeypatch, "never", run)
        nb = in_mode(monkeypatch, "always", run)
        assert py.status[0] == NOT_FINITE and same_bits(py.status, nb.status)
        assert py.columns.keys() == nb.columns.keys()
        for k in py.columns:
            assert same_bits(py.valid[k], nb.valid[k]), k
            v = py.valid[k]
            assert same_bits(py.columns[k][v], nb.columns[k][v]), k
