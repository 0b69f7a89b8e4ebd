"""The hover analysis of many vehicles at once, in array passes.

:class:`VehicleArrays` holds N vehicles as arrays with a leading batch
dimension (rotor quantities ``(N, n)``; vehicles with fewer rotors are padded
with inactive rotors). :func:`evaluate` runs the whole chain of the paper on
them without a Python loop per vehicle: mass properties and dynamic centers,
trim thrust distribution, rotor trim and derivatives, the coupled and the
paper's linear models, eigenvalues, modal properties and the Table 2 control
sensitivities. ``hoverlta analyze`` evaluates a batch of one; the sweep engine
evaluates chunks: both give the same numbers.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.added_mass import added_masses
from hoverlta.core.eig4 import eigvals_batched
from hoverlta.core.linear_model import (
    HoverModel,
    RotorTerms,
    hover_model,
    rotor_controls,
    rotor_damping,
)
from hoverlta.core.mass_matrix import mass_matrix
from hoverlta.core.mass_properties import MassProperties, mass_properties
from hoverlta.core.mixing import mixing_sensitivity, standard_mixings
from hoverlta.core.modes import ModalProperties, modal_properties
from hoverlta.core.restoring import restoring_stiffness
from hoverlta.core.rotor.coefficients import COLLECTIVE_LIMITS, reachable_thrust_coefficients
from hoverlta.core.rotor.hover import hover_coefficients
from hoverlta.core.rotor.power import max_thrust_from_power
from hoverlta.core.rotor.state import RotorHoverState, hover_state, rotor_disks
from hoverlta.core.rotor.trim import TrimError
from hoverlta.core.rotor.trimmed_thrust import max_thrust_trimmed
from hoverlta.core.trim import thrust_distribution, torque_trim_cyclic
from hoverlta.core.vehicle_arrays import ROTOR_FIELDS, VehicleArrays
from hoverlta.model.vehicle import Vehicle

_PER_VEHICLE = ("mass", "empty_mass", "buoyancy", "X_B", "I_xx", "I_yy", "I_zz", "I_xz", "rho")


def _fields(v: Vehicle, n: int) -> dict[str, NDArray]:
    """The :class:`VehicleArrays` fields of one vehicle or batch of variants, ``n`` rotors.

    Every field has a leading dimension of 1 (the same for all variants) or the
    batch size; the added masses are computed from each variant's own geometry
    and density (:func:`hoverlta.analysis.added_mass.added_masses`).
    """
    am = added_masses(v)
    out = {k: np.atleast_1d(np.asarray(getattr(v, k), dtype=float)) for k in _PER_VEHICLE}
    for key, value in (("r_B", v.r_B), ("r_T", v.r_T), ("hull_added_mass", am.hull_translational),
                       ("hull_added_inertia", am.hull_rotational),
                       ("tail_added_mass", am.tail_translational),
                       ("tail_added_inertia", am.tail_rotational)):  # fmt: skip
        out[key] = np.atleast_2d(value)
    # rotors beyond the vehicle's own pad the batch: copies of its first, inactive
    rotors = [v.rotors[j] if j < len(v.rotors) else v.rotors[0] for j in range(n)]
    for k in ROTOR_FIELDS:
        values = np.broadcast_arrays(*(np.asarray(getattr(r, k), dtype=float) for r in rotors))
        out[k] = np.atleast_2d(np.stack(values, axis=-1))
    out["active"] = (np.arange(n) < len(v.rotors))[None, :]
    if rotors[0].twist_law == "tabulated":
        out["twist_table"] = np.array([[[p[1] for p in r.twist_table] for r in rotors]])
    return out


def vehicle_arrays(vehicles: list[Vehicle], rotor_model: str | None = None) -> VehicleArrays:
    """Stack vehicles into :class:`VehicleArrays` (pads rotors to the largest count).

    A vehicle may be a batch of variants of one layout (numeric fields arrays
    of shape ``(m,)``, :func:`hoverlta.model.sweep_apply.apply_parameters`): it
    gives ``m`` rows, and the fields that do not vary over it stay broadcast
    views (no memory per variant). Everything computed from geometry (the
    added masses) is computed for each row from its own values.

    Parameters
    ----------
    vehicles : list of Vehicle
        All must share one twist law, rotor model and DC convention.
    rotor_model : str, optional
        Override of the vehicles' rotor model.
    """
    if not vehicles:
        raise ValueError("no vehicles to evaluate")
    laws = {r.twist_law for v in vehicles for r in v.rotors}
    if len(laws) != 1:
        raise ValueError(f"one twist law per batch, got {sorted(laws)}")
    law = laws.pop()
    models = {rotor_model or v.rotor_model for v in vehicles}
    conventions = {v.dc_convention for v in vehicles}
    if len(models) != 1 or len(conventions) != 1:
        raise ValueError("one rotor model and one DC convention per batch")
    table_x = None
    if law == "tabulated":
        xs = {tuple(p[0] for p in r.twist_table) for v in vehicles for r in v.rotors}
        if len(xs) != 1:
            raise ValueError("tabulated twist: one table of stations per batch")
        table_x = np.array(xs.pop())
    n = max(len(v.rotors) for v in vehicles)
    parts = []
    for v in vehicles:
        f = _fields(v, n)
        rows = max(x.shape[0] for x in f.values())
        parts.append({k: x if x.shape[0] == rows else np.broadcast_to(x, (rows,) + x.shape[1:])
                      for k, x in f.items()})  # fmt: skip
    data = parts[0] if len(parts) == 1 else {
        k: np.concatenate([p[k] for p in parts]) for k in parts[0]
    }  # fmt: skip
    return VehicleArrays(
        **data,
        twist_law=law,
        twist_table_x=table_x,
        rotor_model=models.pop(),
        dc_convention=conventions.pop(),
        g=vehicles[0].g,
    )


@dataclass(frozen=True)
class BatchResult:
    """Everything :func:`evaluate` computes, with a leading batch dimension.

    Attributes
    ----------
    arrays : VehicleArrays
        The inputs.
    props : MassProperties
    thrust : numpy.ndarray, shape (N, n)
        Trim thrusts [N].
    trim_feasible : numpy.ndarray of bool, shape (N,)
    rotor : RotorHoverState
        Per-rotor trim collective, torque, power and derivatives, (N, n).
    torque_trim_cyclic : numpy.ndarray, shape (N, n)
        Longitudinal cyclic cancelling the unbalanced torque [rad].
    coupled, paper : HoverModel
        8-state models with and without the paper's simplifications.
    eig_lon, eig_lat : numpy.ndarray of complex, shape (N, 4)
        Eigenvalues of the paper's 4-state models [1/s].
    modes_lon, modes_lat : ModalProperties
    mixing_weights : numpy.ndarray, shape (N, 7, n, 3)
    mixing_available : numpy.ndarray of bool, shape (N, 7)
    sensitivity : numpy.ndarray, shape (N, 7, 8)
        State derivatives per unit mixing (paper model) [SI per rad].
    max_thrust_untrimmed : numpy.ndarray, shape (N,)
        Sum of per-rotor maximum thrusts from installed power [N].
    max_thrust_trimmed : dict of str to numpy.ndarray
        Trimmed maximum total thrust (zero moment about the CG) for the power
        models ``"independent"`` and ``"shared"`` [N].
    """

    arrays: VehicleArrays
    props: MassProperties
    thrust: NDArray
    trim_feasible: NDArray
    rotor: RotorHoverState
    torque_trim_cyclic: NDArray
    coupled: HoverModel
    paper: HoverModel
    eig_lon: NDArray
    eig_lat: NDArray
    modes_lon: ModalProperties
    modes_lat: ModalProperties
    mixing_weights: NDArray
    mixing_available: NDArray
    sensitivity: NDArray
    max_thrust_untrimmed: NDArray
    max_thrust_trimmed: dict


def _rotor_state(a: VehicleArrays, thrust: NDArray) -> RotorHoverState:
    """Hover state of every rotor (direct trim); :class:`TrimError` for a thrust no
    collective within the limits gives."""
    disks = rotor_disks(a.rho[:, None], a.radius, a.rotor_speed)
    C_T = thrust / disks.force
    blade = dict(solidity=a.solidity, lift_slope=a.lift_slope, twist_law=a.twist_law,
                 twist=None if a.twist_law == "tabulated" else a.twist,
                 twist_table_x=a.twist_table_x, twist_table=a.twist_table)  # fmt: skip
    coef, ok = hover_coefficients(C_T, a.active, model=a.rotor_model, **blade)
    bad = a.active & ~ok
    if np.any(bad):
        i = tuple(int(j) for j in np.argwhere(bad)[0])
        lo, hi = reachable_thrust_coefficients(
            model=a.rotor_model, **{k: (v[i] if k in _PER_ROTOR and v is not None else v)
                                     for k, v in blade.items()})  # fmt: skip
        raise TrimError(
            f"rotor trim failed for thrust T = {float(thrust[i]):.6g} N: no collective within "
            f"limits [{COLLECTIVE_LIMITS[0]:g}, {COLLECTIVE_LIMITS[1]:g}] rad gives C_T = "
            f"{float(C_T[i]):.6g} ({a.rotor_model} inflow): the reachable range there is "
            f"[{float(lo):.6g}, {float(hi):.6g}]",
            i,
        )
    return hover_state(
        disks, thrust, C_T, coef, solidity=a.solidity,
        profile_drag_coefficient=a.profile_drag_coefficient,
        figure_of_merit=a.figure_of_merit, transmission_efficiency=a.transmission_efficiency,
        active=a.active,
    )  # fmt: skip


_PER_ROTOR = ("solidity", "lift_slope", "twist", "twist_table")


def evaluate(a: VehicleArrays, in_plane: bool = False) -> BatchResult:
    """Run the hover analysis on a batch of vehicles.

    Parameters
    ----------
    a : VehicleArrays
    in_plane : bool
        Include the rotor in-plane (flapping) terms in the coupled model.

    Returns
    -------
    BatchResult

    Raises
    ------
    ValueError
        A rotor that cannot be trimmed (the message names the thrust). Use the
        sweep engine for batches where some variants may fail.
    """
    inputs = dict(
        mass=a.mass, I_xx=a.I_xx, I_yy=a.I_yy, I_zz=a.I_zz, I_xz=a.I_xz, r_B=a.r_B,
        hull_added_mass=a.hull_added_mass, hull_added_inertia=a.hull_added_inertia, r_T=a.r_T,
        tail_added_mass=a.tail_added_mass, tail_added_inertia=a.tail_added_inertia,
    )  # fmt: skip
    props = mass_properties(**inputs, empty_mass=a.empty_mass, buoyancy=a.buoyancy, g=a.g,
                            dc_convention=a.dc_convention)  # fmt: skip
    m6 = mass_matrix(**inputs)
    transform = props.dc_transform
    inertia_dc = np.zeros(props.I_xx_DC.shape + (3, 3))
    inertia_dc[..., 0, 0], inertia_dc[..., 1, 1] = props.I_xx_DC, props.I_yy_DC
    inertia_dc[..., 2, 2] = props.I_zz_DC
    load = a.mass * a.g - a.buoyancy
    x = np.where(a.active, a.x, 0.0)
    y = np.where(a.active, a.y, 0.0)
    trim = thrust_distribution(x.T, y.T, load, a.X_B * a.buoyancy, active=a.active.T)
    thrust = trim.thrust.T
    state = _rotor_state(a, thrust)
    b1_trim = torque_trim_cyclic(x, y, a.z, thrust, a.spin * state.torque)
    terms = RotorTerms(
        x=x, y=y, z=a.z, spin=a.spin, thrust=thrust, T_w=state.T_w, T_theta0=state.T_theta0,
        T_Omega=state.T_Omega, Q_w=state.Q_w, Q_theta0=state.Q_theta0, Q_Omega=state.Q_Omega,
        a1_mu=_a1_mu(a, state), tip_speed=a.rotor_speed * a.radius,
    )  # fmt: skip
    k_cg = restoring_stiffness(props.Z_A, props.buoyancy, a.r_B)
    g_cg = rotor_controls(terms)
    paper = hover_model(
        m6, transform, k_cg, rotor_damping(terms), g_cg, paper=True, inertia_dc=inertia_dc
    )
    coupled = hover_model(m6, transform, k_cg, rotor_damping(terms, in_plane=in_plane), g_cg)
    a_lon, _ = paper.longitudinal
    a_lat, _ = paper.lateral
    eig_lon = eigvals_batched(a_lon)
    eig_lat = eigvals_batched(a_lat)
    xi = x + props.X_DC[:, None]
    weights, available = standard_mixings(paper.B, y, xi, a.active)
    sens = mixing_sensitivity(paper.B, weights)
    area = np.pi * a.radius**2
    power_kw = dict(
        rho=a.rho[:, None],
        disk_area=area,
        figure_of_merit=a.figure_of_merit,
        transmission_efficiency=a.transmission_efficiency,
    )
    installed = np.where(a.active, a.installed_power, 0.0)
    t_max = np.where(a.active, max_thrust_from_power(installed, **power_kw), 0.0)
    # padded rotors must not draw on the shared power pool: a vanishing figure of
    # merit makes any thrust on them infinitely expensive
    power_kw["figure_of_merit"] = np.where(a.active, a.figure_of_merit, 1e-12)
    trimmed = {}
    for model in ("independent", "shared"):
        try:
            trimmed[model] = max_thrust_trimmed(
                x,
                y,
                power_model=model,
                installed_power=installed,
                pitching_moment=a.X_B * a.buoyancy,
                **power_kw,
            ).total
        except ValueError:
            trimmed[model] = np.full(a.size, np.nan)
    return BatchResult(
        arrays=a, props=props, thrust=thrust, trim_feasible=trim.feasible, rotor=state,
        torque_trim_cyclic=b1_trim, coupled=coupled, paper=paper, eig_lon=eig_lon,
        eig_lat=eig_lat, modes_lon=modal_properties(eig_lon), modes_lat=modal_properties(eig_lat),
        mixing_weights=weights, mixing_available=available, sensitivity=sens,
        max_thrust_untrimmed=t_max.sum(axis=-1), max_thrust_trimmed=trimmed,
    )  # fmt: skip


def _a1_mu(a: VehicleArrays, state: RotorHoverState) -> NDArray:
    """Hover flapping per advance ratio, ``d a1/d mu = 2 (4/3 theta_75 - lambda)``."""
    x75 = 0.75
    if a.twist_law == "hyperbolic":
        theta75 = state.theta0 + a.twist / x75
    elif a.twist_law == "linear":
        theta75 = state.theta0 + a.twist * x75
    else:
        xs = a.twist_table_x
        k = int(np.clip(np.searchsorted(xs, x75) - 1, 0, xs.size - 2))
        frac = (x75 - xs[k]) / (xs[k + 1] - xs[k])
        table = a.twist_table
        theta75 = state.theta0 + table[..., k] + frac * (table[..., k + 1] - table[..., k])
    lam = state.induced_velocity / (a.rotor_speed * a.radius)
    return 2.0 * (4.0 / 3.0 * theta75 - lam)
