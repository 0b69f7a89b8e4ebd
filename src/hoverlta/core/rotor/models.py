"""Dispatch between the two rotor inflow models by name."""

from __future__ import annotations

from numpy.typing import ArrayLike

from .bemt import AnnularBlade, annular_rotor
from .inflow import RotorCoefficients
from .uniform import uniform_rotor, uniform_rotor_trimmed

__all__ = ["MODELS", "rotor_coefficients", "thrust_coefficient", "trimmed_coefficients"]

MODELS = ("uniform", "annular")


def rotor_coefficients(theta0: ArrayLike, *, model: str, **blade: object) -> RotorCoefficients:
    """C_T, C_Q and derivatives at collective ``theta0`` [rad] with the named model.

    Parameters
    ----------
    theta0 : float or array_like
        Collective pitch [rad].
    model : str
        ``"uniform"`` (:func:`.uniform.uniform_rotor`, Eq. 10) or ``"annular"``
        (:func:`.bemt.annular_rotor`, the Eq. 11 model for any twist law).
    **blade
        Keyword arguments of those functions (solidity, lift_slope, twist_law, ...).
    """
    if model == "uniform":
        return uniform_rotor(theta0, **blade)
    if model == "annular":
        return annular_rotor(theta0, **blade)
    raise ValueError(f"unknown rotor model {model!r}; expected one of {MODELS}")


def thrust_coefficient(theta0: ArrayLike, *, model: str, **blade: object) -> ArrayLike:
    """``C_T`` [-] at collective ``theta0`` [rad]: :func:`rotor_coefficients` ``.C_T``, the same
    bits, without the torque and derivatives the annular model would compute for nothing
    (:meth:`.bemt.AnnularBlade.thrust_coefficient`; a root finder's residual).

    Parameters
    ----------
    theta0 : float or array_like
        Collective pitch [rad].
    model : str
        ``"uniform"`` or ``"annular"``.
    **blade
        As :func:`rotor_coefficients`.
    """
    if model == "annular":
        return AnnularBlade(**blade, theta0=theta0).thrust_coefficient(theta0)
    return rotor_coefficients(theta0, model=model, **blade).C_T


def trimmed_coefficients(
    C_T: ArrayLike, theta0: ArrayLike, *, model: str, **blade: object
) -> RotorCoefficients:
    """Coefficients at a trim point (target ``C_T`` [-], trimmed collective ``theta0`` [rad]).

    The annular model is smooth in theta0 and is evaluated at ``theta0``; the
    uniform model takes its inflow exactly from ``C_T`` (see
    :func:`.uniform.uniform_rotor_trimmed`), so zero thrust gives exactly zero
    dC_T/dtheta0 and dC_T/dwbar.
    """
    if model == "uniform":
        return uniform_rotor_trimmed(C_T, theta0, **blade)
    return rotor_coefficients(theta0, model=model, **blade)
