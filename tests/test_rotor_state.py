"""Dimensional rotor hover state: fields, broadcasting, derivatives by finite differences."""

import dataclasses

import numpy as np
import pytest

from hoverlta.core.rotor.models import rotor_coefficients
from hoverlta.core.rotor.power import installed_power_required
from hoverlta.core.rotor.state import RotorHoverState, rotor_hover_state
from hoverlta.core.rotor.trim import TrimError

ROTOR = dict(  # the Appendix rotor in SI
    rho=1.225,
    radius=3.81,
    rotor_speed=48.0,
    solidity=0.089,
    lift_slope=5.73,
    twist_law="hyperbolic",
    twist=np.radians(6.5),
)
BLADE_KEYS = ("solidity", "lift_slope", "twist_law", "twist")


def thrust_and_torque(theta0, w_s, omega, model):
    """T [N] and Q [N m] from the non-dimensional model, written out independently."""
    R, rho = ROTOR["radius"], ROTOR["rho"]
    c = rotor_coefficients(
        theta0, model=model, wbar=w_s / (omega * R), **{k: ROTOR[k] for k in BLADE_KEYS}
    )
    scale = rho * np.pi * R**2 * (omega * R) ** 2
    return scale * c.C_T, scale * R * c.C_Q


@pytest.mark.parametrize("model", ["annular", "uniform"])
@pytest.mark.parametrize("w_s", [0.0, 1.5, -2.0])
@pytest.mark.parametrize("thrust", [0.0, 1.2e4, 2.2e4, -5e3])
def test_dimensional_derivatives_match_finite_differences(model, w_s, thrust):
    s = rotor_hover_state(thrust, model=model, shaft_velocity=w_s, **ROTOR)
    th, om = float(s.theta0), ROTOR["rotor_speed"]
    T0, Q0 = thrust_and_torque(th, w_s, om, model)
    assert T0 == pytest.approx(thrust, abs=1e-8)
    assert s.torque == pytest.approx(Q0, rel=1e-11)
    h = {"theta0": 1e-6, "w": 1e-4, "Omega": 1e-4}
    args = {
        "theta0": lambda d: (th + d, w_s, om),
        "w": lambda d: (th, w_s + d, om),
        "Omega": lambda d: (th, w_s, om + d),
    }
    # uniform inflow at zero thrust in hover: C_T ~ dtheta |dtheta|, differences are O(step)
    kink = model == "uniform" and thrust == 0.0 and w_s == 0.0

    def central(var, i, step):
        up, dn = (
            thrust_and_torque(*args[var](step), model),
            thrust_and_torque(*args[var](-step), model),
        )
        return (up[i] - dn[i]) / (2 * step)

    for var in args:
        for i, q in enumerate("TQ"):
            value, fd = getattr(s, f"{q}_{var}"), central(var, i, h[var])
            if kink and var != "Omega" and q == "T":
                # the derivative is exactly 0 and the difference quotient is O(step) (plus
                # ~1e-7 N s/m in w from the 1e-12 rad trim residual of theta0)
                assert value == 0.0
                assert abs(central(var, i, h[var] / 2)) <= 0.5 * abs(fd) * (1 + 1e-3) + 1e-6
            else:
                assert value == pytest.approx(fd, rel=1e-6, abs=1e-6), (var, q)


def test_omega_derivatives_in_hover_are_twice_over_omega():
    s = rotor_hover_state(np.array([0.0, 8e3, 2e4]), model="annular", **ROTOR)
    np.testing.assert_allclose(s.T_Omega, 2.0 * s.thrust / ROTOR["rotor_speed"], rtol=1e-15)
    np.testing.assert_allclose(s.Q_Omega, 2.0 * s.torque / ROTOR["rotor_speed"], rtol=1e-15)


def test_uniform_model_has_zero_control_and_damping_at_zero_thrust():
    s = rotor_hover_state(np.zeros(3), model="uniform", **ROTOR)
    for f in dataclasses.fields(RotorHoverState):
        assert np.all(np.isfinite(getattr(s, f.name))), f.name
    assert np.all(s.T_theta0 == 0.0) and np.all(s.T_w == 0.0) and np.all(s.T_Omega == 0.0)
    annular = rotor_hover_state(0.0, model="annular", **ROTOR)
    assert annular.T_theta0 > 0.4 * rotor_hover_state(2.2e4, model="annular", **ROTOR).T_theta0


def test_power_fields():
    T = np.array([-4e3, 0.0, 1e4, 2.2e4])
    s = rotor_hover_state(
        T, model="annular", figure_of_merit=0.65, transmission_efficiency=0.92, **ROTOR
    )
    area = np.pi * ROTOR["radius"] ** 2
    np.testing.assert_allclose(
        s.induced_velocity, np.sign(T) * np.sqrt(np.abs(T) / (2 * 1.225 * area))
    )
    np.testing.assert_allclose(s.induced_power, np.abs(T) ** 1.5 / np.sqrt(2 * 1.225 * area))
    np.testing.assert_allclose(s.shaft_power, s.induced_power / (0.65 * 0.92))
    np.testing.assert_allclose(
        s.shaft_power,
        installed_power_required(
            T, rho=1.225, disk_area=area, figure_of_merit=0.65, transmission_efficiency=0.92
        ),
    )
    assert np.all(s.torque > 0.0)  # profile torque even at zero and negative thrust


def test_broadcasting_over_a_batch_of_rotors():
    thrust = np.array([[1e4, 1.5e4, 2e4], [0.0, -1e3, 5e3]])  # (batch, n_rotors)
    speed = np.array([46.0, 48.0, 50.0])
    kw = dict(ROTOR, rotor_speed=speed, twist=np.radians([[6.5], [3.0]]))
    s = rotor_hover_state(thrust, model="annular", **kw)
    for f in dataclasses.fields(RotorHoverState):
        assert getattr(s, f.name).shape == (2, 3), f.name
    one = rotor_hover_state(
        -1e3, model="annular", **dict(ROTOR, rotor_speed=48.0, twist=np.radians(3.0))
    )
    assert s.T_w[1, 1] == pytest.approx(float(one.T_w), rel=1e-12)
    assert dataclasses.is_dataclass(s) and s.__dataclass_params__.frozen


def test_impossible_thrust_names_the_thrust():
    with pytest.raises(TrimError, match=r"T = 1e\+06 N"):
        rotor_hover_state(np.array([1e4, 1e6]), model="annular", **ROTOR)
    with pytest.raises(ValueError, match="rotor model"):
        rotor_hover_state(1e4, model="vortex", **ROTOR)
    with pytest.raises(ValueError, match="rotor_speed"):
        rotor_hover_state(1e4, model="annular", **dict(ROTOR, rotor_speed=0.0))
