"""The eigenvalue loop kernels (core.eig4): Python and compiled runs agree bit for bit.

Each function is run with ``HOVERLTA_JIT=never`` (the kernels in Python) and
``always`` (numba-compiled) on random and hostile matrices: repeated and
defective roots, exact zero determinants, complex pairs, huge and tiny scales,
subnormal entries. The compiled results are also checked against
``numpy.linalg.eigvals`` within the kernel's own error bound.
"""

import itertools
import subprocess
import sys

import numpy as np
import pytest

from hoverlta.core import eig4
from test_eig4 import lat_matrices, lon_matrices, matched_error


def hostile_matrices(n: int, rng: np.random.Generator) -> np.ndarray:
    """A stack of n x n matrices that exercise every branch of the kernel."""
    k = 40
    out = [rng.standard_normal((k, n, n))]
    Q, _ = np.linalg.qr(rng.standard_normal((k, n, n)))
    d = rng.standard_normal((k, n))
    d[:, 1] = d[:, 0]  # a non-defective double root
    out.append(Q @ (d[..., None] * np.swapaxes(Q, -1, -2)))
    J = np.diag(np.full(n, -1.0)) + np.diag(np.ones(n - 1), 1)  # one Jordan block
    V = rng.standard_normal((k, n, n))
    out.append(V @ J @ np.linalg.inv(V))
    Z = rng.standard_normal((k, n, n))
    Z[:, :, 0] = 0.0  # exactly zero determinant
    out.append(Z)
    Z2 = rng.standard_normal((k, n, n))
    Z2[:, :, 0] = 0.0
    Z2[:, 1, :] = 0.0  # and a second structural zero
    out.append(Z2)
    R = np.zeros((k, n, n))  # a rotation block: an exact complex pair
    w = rng.uniform(0.1, 3.0, k)
    R[:, 0, 1], R[:, 1, 0] = w, -w
    R[:, 0, 0] = R[:, 1, 1] = rng.uniform(-1, 1, k)
    if n > 2:
        R[:, 2:, 2:] = rng.standard_normal((k, n - 2, n - 2))
    out.append(R @ Q if n > 2 else R)
    out.append(R)
    base = rng.standard_normal((k, n, n))
    for scale in (1e-300, 1e-200, 1e-8, 1e8, 1e200, 1e300):
        out.append(base * scale)
    rows = 10.0 ** rng.uniform(-150, 150, (k, n, 1))  # rows of very different size
    out.append(rows * base / rows.swapaxes(-1, -2))
    out.append(base * 5e-324)  # subnormal entries
    out.append(np.zeros((2, n, n)))
    out.append(np.broadcast_to(np.eye(n), (2, n, n)) * np.array([1.0, -0.25])[:, None, None])
    out.append(np.broadcast_to(np.diag(np.ones(n - 1), 1), (2, n, n)))  # nilpotent
    return np.concatenate(out)


def in_both_modes(monkeypatch, fun, *args, **kwargs):
    results = []
    for mode in ("never", "always"):
        monkeypatch.setenv("HOVERLTA_JIT", mode)
        results.append(fun(*args, **kwargs))
    return results


def assert_same_bits(a, b):
    """Equal bit for bit, signs of zero included (a NaN is a NaN: its sign is not compared)."""
    a, b = np.array(a), np.array(b)
    assert a.shape == b.shape and a.dtype == b.dtype
    for x in (a, b):
        x.real[np.isnan(x.real)] = np.nan
        if np.iscomplexobj(x):
            x.imag[np.isnan(x.imag)] = np.nan
    assert np.array_equal(a.view(np.uint8), b.view(np.uint8))


@pytest.mark.parametrize("n", [1, 2, 3, 4])
@pytest.mark.parametrize("sort", [True, False])
def test_eigenvalues_equal_in_both_modes(n, sort, monkeypatch, rng):
    A = hostile_matrices(n, rng) if n > 1 else rng.standard_normal((50, 1, 1))
    py, jit = in_both_modes(monkeypatch, eig4.eigvals_batched, A, sort=sort)
    assert_same_bits(py, jit)
    if n >= 3:
        fn = eig4.eigvals4 if n == 4 else eig4.eigvals3
        py, jit = in_both_modes(monkeypatch, fn, A, sort=sort, polish=2, fallback=False)
        assert_same_bits(py, jit)


def test_bounds_equal_in_both_modes(monkeypatch, rng):
    A = np.concatenate([hostile_matrices(4, rng), lon_matrices(50, rng), lat_matrices(50, rng)])
    for polish in (0, 1, 3):
        (zp, bp), (zj, bj) = in_both_modes(monkeypatch, eig4.eigvals4_bound, A, polish=polish)
        assert_same_bits(zp, zj)
        assert_same_bits(bp, bj)
    assert np.isinf(bp).any() and (bp == 0.0).any()  # both ends of the bound occur


def _roots_same_bits_in_both_modes(monkeypatch, c):
    """The roots of the coefficient rows ``c`` (4, m): Python and compiled bit for bit."""
    for f, k in [(eig4.quadratic_roots, 2), (eig4.cubic_roots, 3), (eig4.quartic_roots, 4)]:
        (rp, ip), (rj, ij) = in_both_modes(monkeypatch, f, *c[:k])
        for x, y in zip((*rp, *ip), (*rj, *ij), strict=True):
            assert_same_bits(x, y)
    for k in (1, 2, 3, 4):
        py, jit = in_both_modes(monkeypatch, eig4.polynomial_roots, list(c[:k]))
        assert_same_bits(py, jit)
        assert py.shape == (k, c.shape[1])


def test_polynomial_roots_equal_in_both_modes(monkeypatch, rng):
    c = rng.standard_normal((4, 300))
    c[:, :50] = np.round(c[:, :50])  # repeated and zero roots
    c[3, 50:100] = 0.0
    c[2:, 100:150] = 0.0
    c[:, 150:160] = 0.0
    c[:, 160:200] *= 1e150
    _roots_same_bits_in_both_modes(monkeypatch, c)


def test_charpoly_equal_in_both_modes(monkeypatch, rng):
    for n in (1, 2, 3, 4):
        A = hostile_matrices(n, rng) if n > 1 else rng.standard_normal((5, 1, 1))
        py, jit = in_both_modes(monkeypatch, eig4.charpoly_coefficients, A)
        assert_same_bits(py, jit)
        entries = [[np.abs(A[:, i, j]) for j in range(n)] for i in range(n)]
        py, jit = in_both_modes(monkeypatch, eig4.charpoly_from_entries, entries, absolute=True)
        for x, y in zip(py, jit, strict=True):
            assert_same_bits(x, y)


def test_roots_of_known_polynomials():
    # independent of the matrices: the solvers on polynomials with known roots
    (r1, r2), (i1, i2) = eig4.quadratic_roots(np.array([-3.0, 2.0]), np.array([2.0, 5.0]))
    np.testing.assert_array_equal(r1 + 1j * i1, [2.0, -1.0 + 2.0j])
    np.testing.assert_array_equal(r2 + 1j * i2, [1.0, -1.0 - 2.0j])
    z = eig4.polynomial_roots([np.array([-6.0]), np.array([11.0]), np.array([-6.0])])
    np.testing.assert_allclose(np.sort(z.real[:, 0]), [1.0, 2.0, 3.0], rtol=0, atol=1e-14)
    z = eig4.polynomial_roots([np.array([0.0]), np.array([5.0]), np.array([0.0]), np.array([4.0])])
    np.testing.assert_allclose(np.sort_complex(z[:, 0]), [-2j, -1j, 1j, 2j], rtol=0, atol=1e-14)
    z = eig4.polynomial_roots([np.array([1.0]), np.array([2.0]), np.array([0.0]), np.array([0.0])])
    assert np.sum(z[:, 0] == 0.0) == 2  # deflated exactly


def test_compiled_kernel_within_its_bound_of_lapack(monkeypatch, rng):
    monkeypatch.setenv("HOVERLTA_JIT", "always")
    A = np.concatenate([rng.standard_normal((400, 4, 4)), lon_matrices(200, rng)])
    z, bound = eig4.eigvals4_bound(A)
    ref = np.linalg.eigvals(A)
    ok = np.all(bound <= 1e-10 * (1 + np.abs(z)), axis=-1)
    assert ok.mean() > 0.99
    perms = np.array(list(itertools.permutations(range(4))))
    cand = ref[:, perms]  # (N, 24, 4): LAPACK's roots in every order
    best = np.abs(cand - z[:, None, :]).max(axis=-1).argmin(axis=-1)
    err = np.abs(z - cand[np.arange(len(z)), best])  # per root, matched
    lapack = 1e-14 * (1 + np.abs(A).max(axis=(-1, -2)))[:, None]
    assert np.all(err[ok] <= bound[ok] + lapack[ok])
    # the fallback takes the rest: the public result agrees with LAPACK everywhere
    assert matched_error(eig4.eigvals4(A), ref).max() < 1e-9


def test_import_loads_no_compiler():
    code = "import hoverlta.core.eig4, sys; print('numba' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


@pytest.mark.filterwarnings("error")
def test_hostile_coefficients_equal_in_both_modes_and_raise_nothing(monkeypatch):
    # Python raises on a division by zero or a math domain error where compiled code
    # returns inf/NaN: the kernels must never get there, whatever the input
    vals = np.array([0.0, -0.0, 1.0, -3.0, np.inf, -np.inf, np.nan, 1e300, 5e-324])
    c = np.array(list(itertools.product(vals, repeat=4))).T
    _roots_same_bits_in_both_modes(monkeypatch, c)
