"""Vectorised trim of the collective: against brentq, limits, zero and negative thrust."""

import numpy as np
import pytest
from scipy.optimize import brentq

from hoverlta.core.rotor.bemt import annular_rotor
from hoverlta.core.rotor.models import rotor_coefficients
from hoverlta.core.rotor.trim import TrimError, bracketed_root, collective_for_thrust_coefficient

BLADE = dict(solidity=0.089, lift_slope=5.73)
CASES = [
    dict(twist_law="hyperbolic", twist=np.radians(6.5)),
    dict(twist_law="linear", twist=0.0),
    dict(twist_law="linear", twist=-0.3),
    dict(
        twist_law="tabulated",
        twist=0.0,
        twist_table_x=[0.0, 0.5, 1.0],
        twist_table=[0.2, 0.0, -0.1],
    ),
]


@pytest.mark.parametrize("model", ["annular", "uniform"])
@pytest.mark.parametrize("case", CASES, ids=lambda c: f"{c['twist_law']}{c['twist']:.2f}")
@pytest.mark.parametrize("C_T", [0.0, 0.0119, -0.004, 1e-7])
def test_matches_brentq_on_scalars(model, case, C_T):
    kw = dict(BLADE, **case)
    theta0 = collective_for_thrust_coefficient(C_T, model=model, **kw)

    def f(th):
        return float(rotor_coefficients(th, model=model, **kw).C_T) - C_T

    ref = brentq(f, -0.5, 0.5, xtol=1e-14, rtol=4 * np.finfo(float).eps, maxiter=1000)
    assert abs(float(theta0) - ref) < 2e-12


def test_vectorised_batch_with_broadcast_parameters():
    C_T = np.array([-0.006, -1e-5, 0.0, 0.003, 0.0119])[:, None]
    twist = np.radians([0.0, 3.0, 6.5, 10.0])
    kw = dict(BLADE, twist_law="hyperbolic", twist=twist)
    theta0 = collective_for_thrust_coefficient(C_T, **kw)
    assert theta0.shape == (5, 4)
    np.testing.assert_allclose(
        annular_rotor(theta0, **kw).C_T, np.broadcast_to(C_T, (5, 4)), atol=1e-15
    )
    assert np.all(np.diff(theta0, axis=0) > 0.0)  # monotonic in thrust


def test_zero_twist_zero_thrust_is_zero_collective():
    assert collective_for_thrust_coefficient(0.0, twist_law="linear", twist=0.0, **BLADE) == 0.0


def test_no_solution_within_limits_raises_a_clear_value_error():
    with pytest.raises(TrimError, match=r"limits \[-0.1, 0.1\] rad gives C_T = 0.05") as info:
        collective_for_thrust_coefficient(
            np.array([0.001, 0.05]), collective_limits=(-0.1, 0.1), **BLADE
        )
    assert isinstance(info.value, ValueError) and info.value.index == (1,)
    with pytest.raises(ValueError, match="increasing"):
        collective_for_thrust_coefficient(0.0, collective_limits=(0.1, -0.1), **BLADE)


def test_bracketed_root_on_hard_functions():
    target = np.array([0.0, 1e-20, -0.01, 0.2])
    root = bracketed_root(lambda x, i: x * np.abs(x) - target[i], -0.5, np.full(4, 0.5))
    np.testing.assert_allclose(root, np.sign(target) * np.sqrt(np.abs(target)), rtol=0, atol=1e-12)
    assert abs(bracketed_root(lambda x, i: x**9, -1.0, 2.0)) < 1e-12
    with pytest.raises(ValueError, match="same sign"):
        bracketed_root(lambda x, i: x + 2.0, -1.0, 1.0)
