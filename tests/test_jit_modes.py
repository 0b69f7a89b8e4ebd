"""Loop kernels of the modes, mixings and sweep columns: Python and compiled runs agree
bit for bit, and the kernels agree with independent methods (issue 13, speed).

The kernels: :func:`hoverlta.core.paper_modes._axis_kernel` (mode slots and codes),
:func:`hoverlta.core.paper_modes._mode_list_kernel` (one vehicle's modes: eigenvectors,
participation), :func:`hoverlta.core.modes._modal_kernel` (modal properties),
:func:`hoverlta.core.mixing._table2_kernel` (the geared Table 2 mixings),
:func:`hoverlta.core.mixing._sensitivity_kernel` (all mixings' control
sensitivities in one pass), ``_clean_kernel`` and
:func:`hoverlta.sweeps.engine._not_finite_kernel` (overflow check).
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
from hoverlta.core.modes import (
    classify_modes,
    eigen_decomposition,
    modal_properties,
    participation_factors,
)
from hoverlta.core.paper_modes import (
    AXES,
    _general_codes,
    axis_matrix,
    axis_mode_list,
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


# --- one vehicle's modes (axis_mode_list: _mode_list_kernel) and modal_properties ----------

_MODE_FIELDS = ("name", "eigenvalue", "natural_frequency", "damping_ratio", "period",
                "time_constant", "is_oscillatory", "at_origin", "dominant_state")  # fmt: skip


def _rows_of(model, ok, limit):
    """``(AxisModes, a4, index)`` of up to ``limit`` vehicles per axis of a batch whose axis
    the kernel names (not the general method; finite)."""
    modes = paper_modes(model, ok)
    derivatives = model.derivatives() if hasattr(model, "derivatives") else model
    out = []
    for axis, am in modes.items():
        fine = ok & ~am.general & np.all(np.isfinite(am.matrix), axis=(1, 2))
        rows = np.flatnonzero(fine)[:limit]
        for k, a4 in zip(rows, axis_matrix(derivatives, axis, am.matrix, rows), strict=True):
            out.append((am, a4, int(k)))
    return out


@pytest.fixture(scope="module")
def design_rows():
    """The bundled designs at the file's payload, 0 lbf and 2500 lbf, with the CB through
    the CG and below it (near-zero yaw roots ~1e-5 1/s, pairs, three real roots)."""
    from hoverlta.analysis.hover import analyze

    out = []
    for name in ("birotor", "trirotor", "quadrotor"):
        v = load_vehicle(name)
        for w in (v, v.with_options(payload_mass=0.0), v.with_options(payload_mass=1134.0),
                  v.with_options(Z_B=0.05), v.with_options(Z_B=-0.5)):  # fmt: skip
            a = analyze(w)
            out += [(am, a.state_space(axis)[0], 0) for axis, am in a.paper_modes.items()
                    if not am.general[0]]  # fmt: skip
    return out


@pytest.fixture(scope="module")
def mode_rows(design_rows, batches):
    """The designs, vehicles of the test batches and random derivative columns (wide range,
    decoupled blocks)."""
    out = list(design_rows)
    for h in batches:
        out += _rows_of(h.model, h.status == 0, 60)
    out += _rows_of(_random_derivatives(N), np.ones(N, dtype=bool), 150)
    return out


def test_mode_list_python_and_compiled_equal_bit_for_bit(monkeypatch, mode_rows):
    """Every field of every Mode of axis_mode_list in both kernel modes (eigenvectors and
    participation included)."""
    kinds = set()
    for am, a4, k in mode_rows:
        py = in_mode(monkeypatch, "never", lambda: axis_mode_list(am, a4, k))  # noqa: B023
        nb = in_mode(monkeypatch, "always", lambda: axis_mode_list(am, a4, k))  # noqa: B023
        assert len(py) == len(nb)
        for x, y in zip(py, nb, strict=True):
            for f in _MODE_FIELDS:
                assert same_bits(np.asarray(getattr(x, f)), np.asarray(getattr(y, f))), f
            assert list(x.participation) == list(y.participation)
            assert same_bits(list(x.participation.values()), list(y.participation.values()))
            assert same_bits(x.eigenvector, y.eigenvector)
            kinds.add((x.is_oscillatory, x.at_origin))
    assert kinds == {(True, False), (False, False), (False, True)}


def _normalised(v):
    """``v`` with its largest component real positive and unit 2-norm (the convention)."""
    big = np.argmax(np.abs(v))
    return v * (np.abs(v[big]) / v[big]) / np.linalg.norm(v)


def test_mode_vectors_are_eigenvectors_equal_to_lapack_and_the_svd_null_space(mode_rows):
    """Independent methods: each eigenvector has a residual ``|A v - lambda v|`` at rounding
    level, unit norm, its largest component real positive, and equals (normalised alike)
    LAPACK's eigenvector of the nearest eigenvalue and the SVD null vector of ``A - lambda I``
    (the method before the kernel) to the accuracy their conditioning allows."""
    eps = np.finfo(float).eps
    n_pair = n_small = 0
    for am, a4, k in mode_rows:
        lam_l, vec_l = np.linalg.eig(a4)
        scale = np.linalg.norm(a4, 2)
        for mode in axis_mode_list(am, a4, k):
            v, lam = mode.eigenvector, mode.eigenvalue
            assert np.linalg.norm(v) == pytest.approx(1.0, abs=4 * eps)
            big = np.argmax(np.abs(v))
            assert v[big].imag == 0.0 and v[big].real > 0
            assert np.linalg.norm(a4 @ v - lam * v) <= 1e-14 * scale
            # the eigenvalue's separation from the others bounds the vectors' difference
            gap = np.min(np.abs(np.delete(lam_l, np.argmin(np.abs(lam_l - lam))) - lam))
            tol = 2e-14 * scale / gap
            ref = _normalised(vec_l[:, np.argmin(np.abs(lam_l - lam))])
            assert np.max(np.abs(v - ref)) <= tol
            _, _, vh = np.linalg.svd(a4 - lam * np.eye(4))
            assert np.max(np.abs(v - _normalised(np.conj(vh[-1])))) <= tol
            n_pair += mode.is_oscillatory
            n_small += 0 < abs(lam) < 1e-4
    assert n_pair > 100 and n_small > 20


def test_mode_vectors_equal_long_double_inverse_iteration(design_rows):
    """Independent method, componentwise: the eigenvectors of the bundled designs against
    inverse iteration in long double (80-bit) on the same float matrices -- every component
    above 1e-13 to 1e-13 relative (the SVD null vectors before the kernel were off by up to
    2e-7 in the tiny roll rate of the yaw mode)."""
    if np.finfo(np.longdouble).eps >= np.finfo(float).eps:
        pytest.skip("long double is double on this platform")
    ld = np.clongdouble
    for am, a4, k in design_rows:
        A = np.asarray(a4, dtype=np.longdouble).astype(ld)
        for mode in axis_mode_list(am, a4, k):
            lam, x = ld(mode.eigenvalue), np.ones(4, dtype=ld)
            for _ in range(4):  # inverse iteration with an eigenvalue update
                y = _solve_ld(A - lam * np.eye(4, dtype=ld), x)
                x = y / y[np.argmax(np.abs(y))]
                lam = (A @ x)[np.argmax(np.abs(x))] / x[np.argmax(np.abs(x))]
            ref = x / np.sqrt(np.sum(np.abs(x) ** 2))
            v = mode.eigenvector.astype(ld)
            big = np.abs(ref) > 1e-13
            assert np.all(np.abs(v - ref)[big] <= 1e-13 * np.abs(ref)[big]), mode.name
            assert np.all(np.abs(v - ref) <= 1e-15)


def _solve_ld(M, b):
    """``M x = b`` by Gaussian elimination with partial pivoting in the arrays' precision."""
    M, b, n = M.copy(), b.copy(), b.size
    for k in range(n):
        p = k + int(np.argmax(np.abs(M[k:, k])))
        M[[k, p]], b[[k, p]] = M[[p, k]], b[[p, k]]
        if M[k, k] == 0:  # the exact eigenvalue: any large x
            M[k, k] = np.finfo(np.longdouble).eps * (1 + np.max(np.abs(M)))
        f = M[k + 1 :, k] / M[k, k]
        M[k + 1 :] -= f[:, None] * M[k]
        b[k + 1 :] -= f * b[k]
    x = np.zeros_like(b)
    for k in range(n - 1, -1, -1):
        x[k] = (b[k] - M[k, k + 1 :] @ x[k + 1 :]) / M[k, k]
    return x


def test_mode_list_participation_and_names_equal_the_general_method(mode_rows):
    """Independent method: names, dominant states and participations of the kernel against
    classify_modes (LAPACK eigenvectors, |V W| participation) on the same 4-state matrices."""
    for am, a4, k in mode_rows:
        ours = axis_mode_list(am, a4, k)
        ref = classify_modes(*eigen_decomposition(a4), axis=am.axis, A=a4)
        assert [m.name for m in ours] == [m.name for m in ref]
        for m, r in zip(ours, ref, strict=True):
            assert abs(m.eigenvalue - r.eigenvalue) <= 1e-9 * (1 + abs(r.eigenvalue))
            if max(r.participation.values()) - sorted(r.participation.values())[-2] > 1e-6:
                assert m.dominant_state == r.dominant_state
            for s, p in r.participation.items():
                assert m.participation[s] == pytest.approx(p, abs=1e-9)


def test_axis_mode_list_rejects_a_matrix_of_another_model():
    from hoverlta.analysis.hover import analyze

    a = analyze(load_vehicle("trirotor"))
    am = a.paper_modes["longitudinal"]
    a4 = a.state_space("longitudinal")[0].copy()
    assert axis_mode_list(am, a4)  # the model's own matrix
    for i, j in ((1, 1), (2, 0), (3, 2)):
        bad = a4.copy()
        bad[i, j] += 0.1
        with pytest.raises(ValueError, match="4-state matrix"):
            axis_mode_list(am, bad)


def test_modal_properties_python_and_compiled_equal_the_numpy_formulas(monkeypatch):
    """modal_properties (its loop kernel) in both modes, bit for bit, against the formulas in
    numpy on eigenvalues at and near the origin and the tolerance, NaN and infinite ones."""
    rng = np.random.default_rng(4)
    lam = rng.normal(size=(40, 6)) * 10.0 ** rng.uniform(-10, 2, (40, 6))
    lam = lam + 1j * np.where(rng.uniform(size=(40, 6)) < 0.5, 0.0, rng.normal(size=(40, 6)))
    lam[0] = [0, 1e-9, 1e-9j, -1e-9 + 1e-10j, 2e-9j, -0.0]
    lam[1] = [np.nan, 1j * np.nan, complex(np.nan, 2), complex(0, np.nan), np.inf, -np.inf + 1j]
    for tol in (1e-9, 0.0, 0.3):
        py = in_mode(monkeypatch, "never", lambda: modal_properties(lam, tol))  # noqa: B023
        nb = in_mode(monkeypatch, "always", lambda: modal_properties(lam, tol))  # noqa: B023
        wn = np.abs(lam)
        origin = wn <= tol
        osc = (np.abs(lam.imag) > tol) & ~origin
        aperiodic = ~osc & ~origin
        with np.errstate(all="ignore"):
            ref = {"natural_frequency": wn, "at_origin": origin, "is_oscillatory": osc,
                   "damping_ratio": np.where(origin, np.nan, -lam.real / wn),
                   "period": np.where(osc, 2.0 * np.pi / np.abs(lam.imag), np.nan),
                   "time_constant": np.where(aperiodic, -1.0 / lam.real, np.nan)}  # fmt: skip
        for f, x in ref.items():
            assert same_bits(getattr(py, f), x) and same_bits(getattr(nb, f), x), (f, tol)
    assert modal_properties(2j).period.shape == ()
    with pytest.raises(ValueError, match="origin_tol"):
        modal_properties(lam, -1.0)
