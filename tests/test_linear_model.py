"""The paper's models written out (core.linear_model.paper_model) against the general
6x6/8x8 formulation (hover_model with the paper's simplifications): two methods."""

import numpy as np
import pytest

from hoverlta.analysis.batch import vehicle_arrays
from hoverlta.core.hover import evaluate
from hoverlta.core.linear_model import RotorTerms, hover_model, rotor_controls, rotor_damping
from hoverlta.core.mass_matrix import mass_matrix
from hoverlta.core.restoring import restoring_stiffness
from hoverlta.core.vehicle_arrays import VariantBlock
from hoverlta.model.loader import load_vehicle


def _general_paper_model(h):
    """The paper's model of a batch through the general builders (batch-major)."""
    a = h.block.a
    p, r = h.props, h.rotor
    m6 = mass_matrix(mass=a.mass, I_xx=a.I_xx, I_yy=a.I_yy, I_zz=a.I_zz, I_xz=a.I_xz,
                     r_A=a.hull_added_mass_centre, hull_added_mass=a.hull_added_mass,
                     hull_added_inertia=a.hull_added_inertia, r_T=a.r_T,
                     tail_added_mass=a.tail_added_mass,
                     tail_added_inertia=a.tail_added_inertia)  # fmt: skip
    terms = RotorTerms(x=h.x.T, y=h.y.T, z=h.z.T, spin=h.spin.T, thrust=r.thrust.T,
                       T_w=r.T_w.T, T_theta0=r.T_theta0.T, T_Omega=r.T_Omega.T, Q_w=r.Q_w.T,
                       Q_theta0=r.Q_theta0.T, Q_Omega=r.Q_Omega.T)  # fmt: skip
    j = np.zeros(p.I_xx_DC.shape + (3, 3))
    j[:, 0, 0], j[:, 1, 1], j[:, 2, 2] = p.I_xx_DC, p.I_yy_DC, p.I_zz_DC
    k_cg = restoring_stiffness(p.Z_A, p.buoyancy, a.r_B)
    return hover_model(m6, p.dc_transform, k_cg, rotor_damping(terms), rotor_controls(terms),
                       paper=True, inertia_dc=j)  # fmt: skip


def _vehicles():
    rng = np.random.default_rng(4)
    out = []
    for name in ("birotor", "trirotor", "quadrotor"):
        v = load_vehicle(name)
        out.append(v)
        for _ in range(3):  # CB aft of the CG, other payloads and heights, product of inertia
            out.append(v.with_options(
                Z_B=v.Z_B * rng.uniform(0.5, 1.5), payload_mass=rng.uniform(0, 4000),
                I_xz=v.I_xz * rng.uniform(-2, 2),
                X_B=0.0 if name == "birotor" else rng.uniform(-0.5, 0.5)))  # fmt: skip
    return out


@pytest.mark.parametrize("index", range(12))
def test_written_out_paper_model_equals_the_general_formulation(index):
    v = _vehicles()[index]
    h = evaluate(VariantBlock(vehicle_arrays([v]), slice(0, 1)))
    assert h.status[0] == 0
    ref = _general_paper_model(h)
    a8, b8 = h.model.full
    scale_a = np.abs(ref.A).max(axis=(-1, -2), keepdims=True)
    np.testing.assert_allclose(a8, ref.A, rtol=1e-12, atol=1e-14 * scale_a.max())
    np.testing.assert_allclose(b8, ref.B, rtol=1e-12, atol=1e-14 * np.abs(ref.B).max())
    # the nonzero pattern is the same (no entry that is rounding in one and 0 in the other)
    np.testing.assert_array_equal(a8 != 0, ref.A != 0)
