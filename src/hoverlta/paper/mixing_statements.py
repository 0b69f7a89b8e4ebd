"""The paper's statements about control mixing, regenerated with :func:`design_mix`.

Table 2's geared collective, the trirotor's zero-side-force and pure-yaw
mixes, the quadrotor's proportioned lateral cyclic and the yaw rotation
points, each as a :class:`MixingStatement` with hoverlta's value (SI) and how
it was computed. Published values are compared by the report, not here.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hoverlta.analysis.hover import HoverAnalysis, analyze
from hoverlta.analysis.mixing_design.accelerations import (
    mix_accelerations,
    named_control_vector,
    rotation_point,
)
from hoverlta.analysis.mixing_design.design import design_mix
from hoverlta.analysis.rows import Row, finite_or_none
from hoverlta.model.loader import load_vehicle

__all__ = ["MixingStatement", "paper_mixing_statements"]


@dataclass(frozen=True)
class MixingStatement:
    """One of the paper's mixing statements as hoverlta computes it.

    Attributes
    ----------
    key : str
        Identifier; the published value's id where the paper prints one
        (``published_id``), else a hoverlta name.
    configuration : str
    quantity : str
    value : float or None
        hoverlta's value in SI (``unit``) or dimensionless.
    unit : str
        SI unit of ``value`` (``""`` for ratios).
    kind : str
        Kind for display conversion (:data:`hoverlta.model.display.SI_UNIT`).
    how : str
        How it was computed.
    published_id : str or None
        The id in ``published-values.csv`` this regenerates (compared by the
        report, not here).
    """

    key: str
    configuration: str
    quantity: str
    value: float | None
    unit: str
    kind: str
    how: str
    published_id: str | None = None

    def row(self) -> Row:
        """As an :class:`hoverlta.analysis.rows.Row` for tables."""
        return Row(
            self.key,
            f"{self.configuration}: {self.quantity}",
            self.value,
            self.kind,
            None,
            self.how,
        )

    def to_dict(self) -> dict:
        """JSON-ready dictionary (``value`` SI in ``unit``; NaN as None)."""
        return {
            "key": self.key,
            "configuration": self.configuration,
            "quantity": self.quantity,
            "value": finite_or_none(self.value),
            "unit": self.unit,
            "how": self.how,
            "published_id": self.published_id,
        }


def _analyses(analyses: Mapping[str, HoverAnalysis] | None) -> dict[str, HoverAnalysis]:
    if analyses is not None:
        return dict(analyses)
    return {name: analyze(load_vehicle(name)) for name in ("birotor", "trirotor", "quadrotor")}


def _idx(analysis: HoverAnalysis, rotor_pred) -> list[int]:
    return [i for i, r in enumerate(analysis.vehicle.rotors) if rotor_pred(r)]


def _group(analysis: HoverAnalysis, rotor_pred, control: str) -> NDArray[np.float64]:
    """One control on a group of rotors, tied (3 n,) [rad per unit]."""
    names = analysis.vehicle.rotor_names
    return np.sum(
        [
            named_control_vector(analysis, f"{names[i]}_{control}")
            for i in _idx(analysis, rotor_pred)
        ],
        axis=0,
    )


def paper_mixing_statements(
    analyses: Mapping[str, HoverAnalysis] | None = None, model: str = "paper"
) -> list[MixingStatement]:
    """The paper's mixing statements regenerated with :func:`design_mix`.

    Uses the bundled vehicles at full payload (or the given analyses, keyed
    ``"birotor"``, ``"trirotor"``, ``"quadrotor"``). Rows:

    - Table 2 geared collective (q_dot = 0): the trirotor's tail-rotor and the
      quadrotor's front-pair collective ratio, designed with the collectives
      as variables (w_dot and q_dot, p_dot, u_dot, v_dot = 0 constrained; r_dot
      from rotor torque free), compared in ``how`` with
      ``mixing_weights()["geared_collective"]``; and its w_dot.
    - Trirotor yaw with zero side force: main-rotor lateral cyclic added to
      the differential cyclic for v_dot = 0; the yaw moment increase
      (paper: "about 25 %") and the roll-to-yaw acceleration ratio ("40 %
      larger"); and the fully mixed pure yaw (lateral differential collective
      added to cancel the roll) per degree.
    - Quadrotor lateral cyclic proportioned for no side force (front pair
      right, rear pair left, largest 1 deg): its yaw acceleration relative to
      equal lateral cyclic (paper: reduced "by about 85 %", read *to*).
    - Yaw rotation points ``-v_dot / r_dot`` ahead of the DC: trirotor
      differential cyclic (paper: about 10 ft); quadrotor equal lateral
      cyclic (paper: about 16 ft) and its roll-to-yaw ratio ("a little
      larger"); birotor/quadrotor differential cyclic.

    Published values are not compared here (see ``published_id``).

    Parameters
    ----------
    analyses : mapping of str to HoverAnalysis, optional
    model : {"paper", "coupled"}

    Returns
    -------
    list of MixingStatement
    """
    an = _analyses(analyses)
    tri, quad, bi = an["trirotor"], an["quadrotor"], an["birotor"]
    rows: list[MixingStatement] = []

    def add(key, cfg, quantity, value, unit, kind, how, published_id=None) -> None:
        v = None if value is None else float(value)
        rows.append(MixingStatement(key, cfg, quantity, v, unit, kind, how, published_id))

    def front(r) -> bool:
        return r.x > 0.0

    def rear(r) -> bool:
        return r.x <= 0.0

    # --- geared collective (Table 2): collectives only, q_dot = 0 --------------------
    for cfg, a, pid, wid in (
        ("trirotor", tri, "t2_gearing_tri", "t2_geared_wdot_tri"),
        ("quadrotor", quad, "t2_gearing_quad", "t2_geared_wdot_quad"),
    ):
        d = design_mix(a, {"w_dot": -1.0}, free=("r_dot",), controls="*_collective", model=model)
        peak = float(np.max(np.abs(d.mix[:, 0])))

        def ratio(col: NDArray, a=a, cfg=cfg) -> float:
            f, r = np.mean(col[_idx(a, front)]), np.mean(col[_idx(a, rear)])
            return float(r / f if cfg == "trirotor" else f / r)

        group = "tail rotor / front rotors" if cfg == "trirotor" else "front pair / rear pair"
        ref = a.mixing_weights().get("geared_collective")
        ref_txt = "" if ref is None else f"; mixing_weights() gives {ratio(ref[:, 0]):.4f}"
        add(pid, cfg, f"geared collective ratio for q_dot = 0 ({group})", ratio(d.mix[:, 0]),
            "", "dimensionless",
            "design_mix(w_dot up; u, v, p, q_dot = 0; r_dot free; each rotor's collective a "
            f"variable): minimum norm, exact={d.exact}; ratio of the collectives{ref_txt}",
            pid)  # fmt: skip
        add(f"geared_wdot_{cfg}", cfg, "geared collective w_dot_DC (largest collective 1)",
            d.achieved[2] / peak, "m/s^2/rad", "accel_per_angle",
            "achieved w_dot of the geared mix per unit of its largest collective", wid)  # fmt: skip

    # --- trirotor: yaw with zero side force -------------------------------------------
    base = named_control_vector(tri, "differential_cyclic")
    b0 = mix_accelerations(tri, base, model)
    front_lat = _group(tri, front, "lateral_cyclic")
    others = ("u_dot", "w_dot", "p_dot", "q_dot", "r_dot")
    zs = design_mix(tri, {"v_dot": 0.0}, free=others, controls=[front_lat], base=base, model=model)
    a1 = zs.accelerations()
    add("tri_zero_side_force_cyclic", "trirotor",
        "front-rotor lateral cyclic for zero side force per unit differential cyclic",
        zs.coefficients[0], "rad/rad", "dimensionless",
        "design_mix(v_dot = 0, rest free; base = differential_cyclic; variable = equal lateral "
        f"cyclic on the front rotors): exact={zs.exact}")  # fmt: skip
    add("txt_tri_yaw_gain", "trirotor", "yaw moment increase with zero-side-force mixing",
        a1["r_dot"] / b0["r_dot"] - 1.0, "", "dimensionless",
        "r_dot(differential cyclic + zero-side-force lateral cyclic) / r_dot(differential "
        "cyclic) - 1", "txt_tri_yaw_gain")  # fmt: skip
    add("txt_tri_roll_yaw", "trirotor", "initial roll / yaw acceleration, zero-side-force mix",
        abs(a1["p_dot"]) / abs(a1["r_dot"]), "", "dimensionless",
        "|p_dot| / |r_dot| of the same mix (both rad/s^2)", "txt_tri_roll_yaw")  # fmt: skip
    add("txt_tri_yaw_point", "trirotor", "yaw rotation point ahead of the DC, differential cyclic",
        rotation_point(b0["v_dot"], b0["r_dot"]), "m", "length",
        "-v_dot_DC / r_dot of the differential cyclic (front rotors opposite fore-aft cyclic, "
        "tail rotor lateral cyclic)", "txt_tri_yaw_point")  # fmt: skip
    add("tri_dcyc_roll_yaw", "trirotor", "initial roll / yaw acceleration, differential cyclic",
        b0["p_dot"] / b0["r_dot"], "", "dimensionless",
        "p_dot / r_dot of the differential cyclic, signed (< 0: roll to the left; the paper: "
        "'a small roll acceleration to the left', from the tail rotor's height)")  # fmt: skip
    bi_r = mix_accelerations(bi, "differential_cyclic", model)["r_dot"]
    pure = design_mix(tri, {"v_dot": 0.0, "p_dot": 0.0}, free=("u_dot", "w_dot", "q_dot", "r_dot"),
                      controls=[front_lat, "differential_lateral_collective"], base=base,
                      model=model)  # fmt: skip
    add("tri_pure_yaw_rdot", "trirotor",
        "pure yaw (no side force, no roll) r_dot per unit differential cyclic",
        pure.achieved[5], "rad/s^2/rad", "angaccel_per_angle",
        "design_mix(v_dot = p_dot = 0; base = differential_cyclic; variables: equal front "
        f"lateral cyclic, differential lateral collective): exact={pure.exact}; "
        f"{pure.coefficients[1]:.4f} rad of differential lateral collective per rad; "
        f"birotor differential cyclic: {bi_r:.4g} rad/s^2/rad")  # fmt: skip

    add("tri_pure_yaw_vs_birotor", "trirotor",
        "pure-yaw mix r_dot relative to the birotor's differential cyclic",
        pure.achieved[5] / bi_r, "", "dimensionless",
        "r_dot(trirotor pure yaw mix) / r_dot(birotor differential cyclic), both per unit "
        "differential cyclic (paper: 'about twice the level')")  # fmt: skip

    # --- quadrotor: lateral cyclic for yaw --------------------------------------------
    front_col = _group(quad, front, "lateral_cyclic")
    rear_col = _group(quad, rear, "lateral_cyclic")
    ae = mix_accelerations(quad, front_col - rear_col, model)
    prop = design_mix(quad, "yaw", free=("u_dot", "w_dot", "p_dot", "q_dot"),
                      controls=[front_col, rear_col], model=model)  # fmt: skip
    add("txt_quad_yaw_eff", "quadrotor",
        "yaw effectiveness of lateral cyclic proportioned for no side force, relative to equal "
        "lateral cyclic", prop.achieved[5] / ae["r_dot"], "", "dimensionless",
        "design_mix(yaw with v_dot = 0; variables: front-pair and rear-pair lateral cyclic; "
        "largest 1) r_dot over r_dot(front +1, rear -1): rear/front cyclic "
        f"{prop.coefficients[1] / prop.coefficients[0]:.4f}, exact={prop.exact}",
        "txt_quad_yaw_eff")  # fmt: skip
    add("quad_prop_rotation_point", "quadrotor", "yaw rotation point, proportioned lateral cyclic",
        prop.rotation_point, "m", "length",
        "-v_dot_DC / r_dot of the proportioned mix (no side force: the DC)")  # fmt: skip
    add("txt_quad_yaw_point", "quadrotor",
        "yaw rotation point ahead of the DC, equal lateral cyclic (front right, rear left)",
        rotation_point(ae["v_dot"], ae["r_dot"]), "m", "length",
        "-v_dot_DC / r_dot of lateral cyclic +1 on the front pair and -1 on the rear pair",
        "txt_quad_yaw_point")  # fmt: skip
    add("quad_equal_roll_yaw", "quadrotor", "initial roll / yaw acceleration, equal lateral cyclic",
        abs(ae["p_dot"]) / abs(ae["r_dot"]), "", "dimensionless",
        "|p_dot| / |r_dot| of the same mix (paper: 'a little larger')")  # fmt: skip
    for cfg, a in (("birotor", bi), ("quadrotor", quad)):
        s = mix_accelerations(a, "differential_cyclic", model)
        add(f"{cfg}_dcyc_rotation_point", cfg, "yaw rotation point, differential cyclic",
            rotation_point(s["v_dot"], s["r_dot"]), "m", "length",
            "-v_dot_DC / r_dot of the differential (opposite fore-aft) cyclic")  # fmt: skip
    return rows
