"""check_square_stack: the validation in front of the closed-form eigenvalue kernels."""

import numpy as np
import pytest

from hoverlta.core.eig4 import eigvals3, eigvals4
from hoverlta.core.matrix_check import check_square_stack


def test_float64_is_returned_without_copy():
    a = np.arange(18.0).reshape(2, 3, 3)
    assert check_square_stack(a, 3) is a


@pytest.mark.parametrize("dtype", [np.int64, np.int32, np.uint8, np.float32])
def test_other_real_dtypes_become_float64_copies(dtype):
    a = np.arange(16).reshape(4, 4).astype(dtype)
    out = check_square_stack(a, 4)
    assert out.dtype == np.float64 and out is not a
    np.testing.assert_array_equal(out, a.astype(np.float64))


@pytest.mark.parametrize(
    ("value", "message"),
    [
        (np.zeros((3, 3), dtype=complex), "expected real matrices"),
        (np.zeros((3, 3), dtype=bool), "expected real matrices"),
        (np.array([["a"] * 3] * 3), "expected real matrices"),
        (np.zeros((3, 4)), r"expected square matrices of shape \(..., n, n\), got \(3, 4\)"),
        (np.zeros(3), r"expected square matrices"),
        (np.zeros((4, 4)), "expected 3x3 matrices, got 4x4"),
        (np.array([[0.0, np.nan, 0.0]] * 3), "matrix entries must be finite"),
        (np.array([[0.0, np.inf, 0.0]] * 3), "matrix entries must be finite"),
    ],
)
def test_bad_stacks_are_rejected(value, message):
    with pytest.raises(ValueError, match=message):
        check_square_stack(value, 3)


def test_non_contiguous_and_read_only_stacks_give_the_same_eigenvalues():
    rng = np.random.default_rng(3)
    a = rng.normal(size=(5, 4, 4))
    ref = eigvals4(a)
    view = np.swapaxes(np.swapaxes(a, -1, -2).copy(), -1, -2)  # same values, Fortran-like
    assert not view.reshape(5, 4, 4).flags.c_contiguous
    ro = a.copy()
    ro.flags.writeable = False
    np.testing.assert_array_equal(eigvals4(view), ref)
    np.testing.assert_array_equal(eigvals4(ro), ref)
    np.testing.assert_array_equal(
        eigvals3(a[:, :3, :3].astype(np.float32)),
        eigvals3(a[:, :3, :3].astype(np.float32).astype(np.float64)),
    )
