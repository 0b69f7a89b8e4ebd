"""Mass properties of a vehicle as a result object (``hoverlta mass``)."""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np

from hoverlta.analysis.added_mass import AddedMasses, added_masses
from hoverlta.analysis.rows import Row, finite_or_none, rows_to_dict
from hoverlta.core.dynamic_center import transformed_mass_matrix
from hoverlta.core.mass_matrix import mass_matrix
from hoverlta.core.mass_properties import MassProperties, mass_properties
from hoverlta.model.vehicle import Vehicle


def vehicle_mass_properties(vehicle: Vehicle, am: AddedMasses | None = None) -> MassProperties:
    """Core mass properties of ``vehicle`` (added masses as used)."""
    am = am if am is not None else added_masses(vehicle)
    return mass_properties(
        mass=vehicle.mass,
        empty_mass=vehicle.empty_mass,
        buoyancy=vehicle.buoyancy,
        I_xx=vehicle.I_xx,
        I_yy=vehicle.I_yy,
        I_zz=vehicle.I_zz,
        I_xz=vehicle.I_xz,
        r_B=vehicle.r_B,
        hull_added_mass=am.hull_translational,
        hull_added_inertia=am.hull_rotational,
        r_T=vehicle.r_T,
        tail_added_mass=am.tail_translational,
        tail_added_inertia=am.tail_rotational,
        g=vehicle.g,
        dc_convention=vehicle.dc_convention,
        r_A=am.hull_centre(vehicle.r_B),
    )


def static_stability_warnings(props: MassProperties, index: int | None = None) -> list[str]:
    """Warnings of static instability: an attitude spring about the DC that is not positive.

    The one place the warning is decided: ``hoverlta mass``, ``analyze``, ``report`` and
    the other commands that analyse a vehicle print it, and their JSON carries it.

    Parameters
    ----------
    props : MassProperties
        Mass properties of one vehicle (arrays of shape ()) or of a batch.
    index : int, optional
        The vehicle of a batch (``None`` for one vehicle).

    Returns
    -------
    list of str
        Empty for a vehicle that is statically stable in pitch and roll.
    """
    pitch, roll = props.pitch_stiffness, props.roll_stiffness
    if index is not None:
        pitch, roll = pitch[index], roll[index]
    out = []
    if float(pitch) <= 0:
        out.append(
            "statically unstable in pitch: the pitch spring about the DC is not "
            "positive (CB not far enough above the DC); no pitch frequency"
        )
    if float(roll) <= 0:
        out.append(
            "statically unstable in roll: the roll spring about the DC is not "
            "positive; no roll frequency"
        )
    return out


def spring_cause(axis: str, spring: float, vehicle: Vehicle) -> str | None:
    """Why an attitude spring gives no frequency (then no closed-form instant center).

    Parameters
    ----------
    axis : {"pitch", "roll"}
    spring : float
        The spring about the DC [N m/rad].
    vehicle : Vehicle

    Returns
    -------
    str or None
        E.g. "the pitch spring about the DC is zero; the CB is at the CG"; None
        for a positive spring.
    """
    if spring > 0:
        return None
    if spring == 0:
        at_cg = vehicle.Z_B == 0 and vehicle.X_B == 0
        return f"the {axis} spring about the DC is zero" + ("; the CB is at the CG" * at_cg)
    return f"the {axis} spring about the DC is negative (statically unstable)"


def undefined_frequencies(props: MassProperties, vehicle: Vehicle) -> dict[str, str]:
    """Reasons for the undamped frequencies and instant centers that are undefined.

    Returns
    -------
    dict of str to str
        ``"pitch"`` / ``"roll"`` -> "no pitch frequency: <cause>", for the axes
        without a frequency (no key for an axis that has one).
    """
    out = {}
    for axis, spring in (("pitch", props.pitch_stiffness), ("roll", props.roll_stiffness)):
        cause = spring_cause(axis, float(np.ravel(spring)[0]), vehicle)
        if cause is not None:
            out[axis] = f"no {axis} frequency: {cause}"
    return out


@dataclass(frozen=True)
class MassResult:
    """Mass properties, added masses and dynamic centers of one vehicle.

    Attributes
    ----------
    vehicle : Vehicle
    added : AddedMasses
    props : MassProperties
        Core result (arrays of shape ()).
    """

    vehicle: Vehicle
    added: AddedMasses
    props: MassProperties

    @property
    def mass_matrix(self) -> np.ndarray:
        """The 6x6 rigid plus added mass matrix about the CG [kg, kg m, kg m^2]."""
        v, a = self.vehicle, self.added
        return mass_matrix(
            mass=v.mass, I_xx=v.I_xx, I_yy=v.I_yy, I_zz=v.I_zz, I_xz=v.I_xz,
            r_A=a.hull_centre(v.r_B),
            hull_added_mass=a.hull_translational, hull_added_inertia=a.hull_rotational,
            r_T=v.r_T, tail_added_mass=a.tail_translational,
            tail_added_inertia=a.tail_rotational,
        )  # fmt: skip

    @property
    def max_residual_coupling(self) -> float:
        """Largest translation-rotation coupling left in DC coordinates [kg m]: the
        general 6x6 matrix transformed with the closed-form DCs (a check; 0 to rounding
        for the consistent convention, the coupling the paper's placement leaves otherwise)."""
        dc_matrix = transformed_mass_matrix(self.mass_matrix, self.props.dc_transform)
        return float(np.max(np.abs(dc_matrix[..., :3, 3:])))

    def warnings(self) -> list[str]:
        """Physical warnings about the vehicle (not input errors): see
        :func:`static_stability_warnings`."""
        return static_stability_warnings(self.props)

    @property
    def longitudinal_ic_height(self) -> float:
        """Longitudinal instant center above the CG [m]."""
        return float(self.props.Z_DC + self.props.Z_IC)

    @property
    def lateral_ic_height(self) -> float:
        """Lateral instant center above the CG [m]."""
        return float(self.props.Z_DC_lateral + self.props.Z_IC_lateral)

    def sections(self) -> dict[str, list[Row]]:
        """The result as titled groups of rows (tables and JSON); a row without a value
        carries the reason in its note."""
        why = undefined_frequencies(self.props, self.vehicle)
        axis = {"omega_theta": "pitch", "pitch_period": "pitch", "Z_IC": "pitch",
                "Z_IC_above_envelope": "pitch", "omega_phi": "roll", "roll_period": "roll",
                "Z_IC_lateral": "roll", "Z_IC_lateral_below_axis": "roll"}  # fmt: skip
        return {
            name: [
                replace(r, note=why.get(axis.get(r.key, ""), r.note))
                if finite_or_none(r.value) is None
                else r
                for r in rows
            ]
            for name, rows in self._sections().items()
        }

    def _sections(self) -> dict[str, list[Row]]:
        v, a, p = self.vehicle, self.added, self.props
        dc = p
        hull_top = v.Z_B + v.hull.max_diameter / 2
        return {
            "totals": [
                Row("mass", "Total mass M (with payload)", v.mass, "mass"),
                Row("payload_mass", "Payload", v.payload_mass, "mass"),
                Row("weight", "Weight M g", float(p.weight), "force"),
                Row("buoyancy", "Buoyant force F_B", v.buoyancy, "force"),
                Row("beta", "Buoyancy ratio beta = F_B / M g", float(p.beta)),
                Row("Z_A", "Resultant aerodynamic force Z_A = F_B - M g", float(p.Z_A), "force"),
                Row("rho", "Air density", v.rho, "density"),
            ],
            "added_mass": [
                Row("fineness_ratio", "Hull fineness ratio L / D", v.hull.fineness_ratio),
                *self._hull_rows(),
                _added("M_Ax", "Hull added mass M_Ax", a.M_Ax, "mass"),
                _added("M_Ay", "Hull added mass M_Ay", a.M_Ay, "mass"),
                _added("M_Az", "Hull added mass M_Az", a.M_Az, "mass"),
                _added("I_A", "Hull added inertia I_A (pitch, yaw)" + " about X_A"
                       * (a.method == "panel"), a.I_A, "inertia"),  # fmt: skip
                _added("M_AT", "Tail added mass M_AT (y, z)", a.M_AT, "mass"),
                _added("I_T_roll", "Tail added inertia, roll", a.I_T[0], "inertia"),
                _added("I_T_pitch", "Tail added inertia, pitch", a.I_T[1], "inertia"),
                _added("I_T_yaw", "Tail added inertia, yaw", a.I_T[2], "inertia"),
                Row("X_B_star", "X_B*: added-mass centre aft of CB", a.X_B_star, "length"),
            ],
            "primed": [
                Row("M_x_prime", "M'_x = M + M_Ax", float(p.M_x), "mass"),
                Row("M_y_prime", "M'_y = M + M_Ay + M_AT", float(p.M_y), "mass"),
                Row("M_z_prime", "M'_z = M + M_Az + M_AT", float(p.M_z), "mass"),
                Row("I_xx_prime", "I'_xx about CG", float(p.I_xx), "inertia"),
                Row("I_yy_prime", "I'_yy about CG", float(p.I_yy), "inertia"),
                Row("I_zz_prime", "I'_zz about CG", float(p.I_zz), "inertia"),
                Row("I_xz_prime", "I'_xz about CG", float(p.I_xz), "inertia"),
            ],
            "dynamic_center": [
                Row("X_DC", "X_DC: longitudinal DC aft of CG", float(dc.X_DC), "length"),
                Row("Z_DC", "Z_DC: longitudinal DC above CG", float(dc.Z_DC), "length"),
                Row(
                    "X_DC_lateral", "X*_DC: lateral DC aft of CG", float(dc.X_DC_lateral), "length"
                ),
                Row("Z_DC_lateral", "Z*_DC: lateral DC above CG", float(dc.Z_DC_lateral), "length"),
                Row("I_xx_DC", "I'_xx about lateral DC", float(p.I_xx_DC), "inertia"),
                Row("I_yy_DC", "I'_yy about longitudinal DC", float(p.I_yy_DC), "inertia"),
                Row("I_zz_DC", "I'_zz about lateral DC", float(p.I_zz_DC), "inertia"),
                Row("I_xz_DC", "I'_xz about lateral DC", float(p.I_xz_DC), "inertia"),
                Row(
                    "residual_coupling",
                    "Coupling left in DC coordinates (6x6 check)",
                    self.max_residual_coupling,
                    "mass_length",
                    note="kg m; zero for the consistent convention",
                ),
            ],
            "springs": [
                Row(
                    "pitch_stiffness",
                    "-dM/dtheta at DC = F_B Z_B - Z_A Z_DC",
                    float(p.pitch_stiffness),
                    "stiffness_angular",
                ),
                Row(
                    "roll_stiffness",
                    "-dL/dphi at DC = F_B (Z_B - Z*_DC) + M g Z*_DC",
                    float(p.roll_stiffness),
                    "stiffness_angular",
                ),
                Row("omega_theta", "omega_theta (pitch)", float(p.omega_theta), "frequency"),
                Row("omega_phi", "omega_phi (roll)", float(p.omega_phi), "frequency"),
                Row(
                    "pitch_period",
                    "Undamped pitch period 2 pi / omega_theta",
                    _period(p.omega_theta),
                    "time",
                ),
                Row(
                    "roll_period",
                    "Undamped roll period 2 pi / omega_phi",
                    _period(p.omega_phi),
                    "time",
                ),
            ],
            "instant_centers": [
                Row("Z_IC", "Z_IC: longitudinal IC above longitudinal DC", float(p.Z_IC), "length"),
                Row(
                    "Z_IC_above_envelope",
                    "Longitudinal IC above the hull envelope",
                    self.longitudinal_ic_height - hull_top,
                    "length",
                ),
                Row(
                    "Z_IC_lateral",
                    "Z*_IC: lateral IC above lateral DC",
                    float(p.Z_IC_lateral),
                    "length",
                ),
                Row(
                    "Z_IC_lateral_below_axis",
                    "Lateral IC below the hull axis",
                    v.Z_B - self.lateral_ic_height,
                    "length",
                ),
            ],
        }

    def _hull_rows(self) -> list[Row]:
        """The hull's coefficients (Lamb's, or the panel method's with its centre)."""
        a = self.added
        if a.method != "panel":
            return [Row("k1", "Lamb k1 (axial)", a.k1),
                    Row("k2", "Lamb k2 (transverse)", a.k2),
                    Row("k_prime", "Lamb k' (rotation)", a.k_prime)]  # fmt: skip
        return [
            Row("k1", "k1 = M_Ax / rho V (panel method)", a.k1),
            Row("k2", "k2 = M_Ay / rho V (panel method)", a.k2),
            Row("k_prime", "k' about the centroid (panel method)", a.k_prime),
            Row("profile_volume", "Volume of the profile", a.profile_volume, "volume",
                note="the added masses are scaled to the file's volume"),
            Row("X_A", "X_A: hull lateral added-mass centre aft of CB", a.X_A, "length"),
        ]  # fmt: skip

    def to_dict(self) -> dict:
        """JSON-ready dict: SI values, keys naming quantities, plus given values."""
        out: dict = {"vehicle": self.vehicle.name, "units": "SI"}
        for name, rows in self.sections().items():
            out[name] = rows_to_dict(rows)
        out["added_mass"]["method"] = self.added.method
        out["given"] = {
            r.key: r.given for rows in self.sections().values() for r in rows if r.given is not None
        }
        dc = self.props
        out["dynamic_center_position"] = {
            "longitudinal": dc.longitudinal_position.tolist(),
            "lateral": dc.lateral_position.tolist(),
            "frame": "body axes from the CG (x forward, y right, z down) [m]",
        }
        out["mass_matrix"] = self.mass_matrix.tolist()
        out["warnings"] = self.warnings()
        out["undefined"] = {  # JSON path -> why its value is null
            f"{name}.{r.key}": r.note
            for name, rows in self.sections().items()
            for r in rows
            if finite_or_none(r.value) is None
        }
        return out


def _period(omega) -> float:
    """Undamped period ``2 pi / omega`` [s]; NaN (undefined) for no frequency (omega 0 or NaN)."""
    w = float(omega)
    return 2 * np.pi / w if w > 0 else float("nan")


def _added(key: str, label: str, v, kind: str) -> Row:
    """A row for an added-mass quantity: the value used, the file's, the computed one."""
    source = "given" if v.given is not None else "computed" if v.computed is not None else "zero"
    return Row(key, label, v.used, kind, v.given, source, v.computed)


def mass_result(vehicle: Vehicle, props: MassProperties, index: int = 0) -> MassResult:
    """The :class:`MassResult` of one vehicle of a batch's mass properties (e.g. of its
    hover analysis, ``HoverAnalysis.props``), without computing them again.

    Parameters
    ----------
    vehicle : Vehicle
    props : MassProperties
        Mass properties of a batch that holds ``vehicle`` at ``index``.
    index : int
    """
    one = {
        f.name: (np.asarray(v)[index] if isinstance(v, np.ndarray) and np.ndim(v) else v)
        for f in fields(props)
        for v in [getattr(props, f.name)]
    }
    return MassResult(vehicle=vehicle, added=added_masses(vehicle), props=MassProperties(**one))


def analyze_mass(vehicle: Vehicle) -> MassResult:
    """Mass properties, added masses, dynamic centers and instant centers.

    Parameters
    ----------
    vehicle : Vehicle

    Returns
    -------
    MassResult
    """
    am = added_masses(vehicle)
    return MassResult(vehicle=vehicle, added=am, props=vehicle_mass_properties(vehicle, am))


__all__ = [
    "MassResult",
    "analyze_mass",
    "mass_result",
    "spring_cause",
    "static_stability_warnings",
    "undefined_frequencies",
    "vehicle_mass_properties",
]
