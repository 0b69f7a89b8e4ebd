"""Mass properties, dynamic center, springs and instant centers (Eqs. 3-7)."""

import numpy as np
import pytest

from hoverlta.analysis.mass import analyze_mass
from hoverlta.core.dynamic_center import transformed_mass_matrix
from hoverlta.core.mass_properties import mass_properties
from hoverlta.model.loader import load_vehicle
from published import FT, LBF, SLUG, printed_tolerance, published

SLUGFT2 = SLUG * FT**2


@pytest.fixture(scope="module")
def bi():
    return analyze_mass(load_vehicle("birotor"))


@pytest.fixture(scope="module")
def bi_paper():
    return analyze_mass(load_vehicle("birotor").with_options(dc_convention="paper"))


def test_totals(bi):
    p = bi.props
    assert float(p.weight) / LBF == pytest.approx(68700, rel=1e-12)
    assert float(p.Z_A) / LBF == pytest.approx(-10000, rel=1e-12)
    # beta = 0.85 at 10,000 lb payload (id txt_payload note): 58700/68700
    assert float(p.beta) == pytest.approx(0.85, abs=0.005)


def test_dynamic_center_closed_forms(bi):
    """Eqs. 4-5 as corrected in model-notes equal the general 6x6 transform."""
    v, p = bi.vehicle, bi.props
    M = v.mass
    MAx, MAy, MAT = 152 * SLUG, 1889 * SLUG, 180 * SLUG
    Mx, My = M + MAx, M + MAy + MAT
    XBs = MAT * 136 * FT / (MAy + MAT)
    assert bi.added.X_B_star == pytest.approx(XBs, rel=1e-12)
    assert float(p.dc.X_DC) == pytest.approx(XBs * (MAy + MAT) / My, rel=1e-12)
    assert float(p.dc.Z_DC) == pytest.approx(24 * FT * MAx / Mx, rel=1e-12)
    assert float(p.dc.X_DC_lateral) == pytest.approx(XBs * (MAy + MAT) / My, rel=1e-12)
    assert float(p.dc.Z_DC_lateral) == pytest.approx(24 * FT * (MAy + MAT) / My, rel=1e-12)


def test_primed_inertias_closed_forms(bi):
    p = bi.props
    ZB, lT = 24 * FT, 136 * FT
    Iyy = (9.446e6 + 7.55e6) * SLUGFT2 + 152 * SLUG * ZB**2 + 180 * SLUG * lT**2
    Ixx = (0.448e6 + 0.212e6) * SLUGFT2 + (1889 + 180) * SLUG * ZB**2
    assert float(p.I_yy) == pytest.approx(Iyy, rel=1e-12)
    assert float(p.I_xx) == pytest.approx(Ixx, rel=1e-12)
    dc = p.dc
    assert float(p.I_yy_DC) == pytest.approx(
        Iyy - float(p.M_x) * float(dc.Z_DC) ** 2 - float(p.M_z) * float(dc.X_DC) ** 2, rel=1e-12
    )
    assert float(p.I_xx_DC) == pytest.approx(
        Ixx - float(p.M_y) * float(dc.Z_DC_lateral) ** 2, rel=1e-12
    )


def test_dc_transformation_removes_all_acceleration_coupling(bi):
    m = transformed_mass_matrix(bi.props.mass_matrix, bi.props.dc.transform)
    scale = np.max(np.abs(bi.props.mass_matrix))
    assert np.max(np.abs(m[:3, 3:])) < 1e-12 * scale
    assert np.max(np.abs(m[3:, :3])) < 1e-12 * scale
    # and the original matrix is coupled (the test could fail)
    assert np.max(np.abs(bi.props.mass_matrix[:3, 3:])) > 1e3


def test_random_geometries_decouple():
    rng = np.random.default_rng(7)
    n = 200
    props = mass_properties(
        mass=rng.uniform(1e3, 1e5, n),
        empty_mass=rng.uniform(1e3, 1e5, n),
        buoyancy=rng.uniform(1e4, 1e6, n),
        I_xx=rng.uniform(1e5, 1e7, n),
        I_yy=rng.uniform(1e6, 1e8, n),
        I_zz=rng.uniform(1e6, 1e8, n),
        I_xz=rng.uniform(-1e5, 1e5, n),
        r_B=rng.uniform(-10, 10, (n, 3)),
        hull_added_mass=rng.uniform(0, 3e4, (n, 3)),
        hull_added_inertia=rng.uniform(0, 1e7, (n, 3)),
        r_T=rng.uniform(-60, 0, (n, 3)),
        tail_added_mass=rng.uniform(0, 3e3, (n, 3)),
        tail_added_inertia=rng.uniform(0, 1e6, (n, 3)),
    )
    m = transformed_mass_matrix(props.mass_matrix, props.dc.transform)
    scale = np.max(np.abs(props.mass_matrix), axis=(-1, -2))
    assert np.all(np.max(np.abs(m[:, :3, 3:]), axis=(-1, -2)) < 1e-11 * scale)
    # kinetic energy is invariant under the change of coordinates
    nu = rng.normal(size=(n, 6))
    p_mat = np.tile(np.eye(6), (n, 1, 1))
    p_mat[:, :3, 3:] = props.dc.transform
    nu_dc = np.einsum("nij,nj->ni", p_mat, nu)
    e_cg = np.einsum("ni,nij,nj->n", nu, props.mass_matrix, nu)
    e_dc = np.einsum("ni,nij,nj->n", nu_dc, m, nu_dc)
    np.testing.assert_allclose(e_dc, e_cg, rtol=1e-10)


def test_no_added_mass_puts_dc_at_cg():
    z3 = np.zeros(3)
    p = mass_properties(
        mass=1e4,
        empty_mass=1e4,
        buoyancy=9e4,
        I_xx=1e6,
        I_yy=2e6,
        I_zz=2e6,
        I_xz=0.0,
        r_B=[1.0, 0.0, -5.0],
        hull_added_mass=z3,
        hull_added_inertia=z3,
        r_T=[-20.0, 0, -5.0],
        tail_added_mass=z3,
        tail_added_inertia=z3,
    )
    assert np.all(p.dc.transform == 0.0)
    assert float(p.I_yy_DC) == 2e6


def test_spring_includes_pendulum_term(bi):
    p = bi.props
    FB, ZB = 58700 * LBF, 24 * FT
    expected = FB * ZB - float(p.Z_A) * float(p.dc.Z_DC)
    assert float(p.pitch_stiffness) == pytest.approx(expected, rel=1e-12)
    zs = float(p.dc.Z_DC_lateral)
    assert float(p.roll_stiffness) == pytest.approx(
        FB * (ZB - zs) + float(p.weight) * zs, rel=1e-12
    )


def test_pitch_and_roll_periods(bi):
    # "a period of about 24 s" (txt_long_period), "about 6 s" (txt_lat_period): the
    # undamped attitude periods; "about" an integer -> +-0.5 s.
    assert 2 * np.pi / float(bi.props.omega_theta) == pytest.approx(
        published("txt_long_period"), abs=0.5
    )
    assert 2 * np.pi / float(bi.props.omega_phi) == pytest.approx(
        published("txt_lat_period"), abs=0.5
    )


def test_lateral_instant_center(bi):
    # txt_ZICstar: 1.97 ft above the lateral DC (consistent convention)
    assert float(bi.props.Z_IC_lateral) / FT == pytest.approx(
        published("txt_ZICstar"), abs=printed_tolerance("txt_ZICstar")
    )


@pytest.mark.xfail(
    strict=True,
    reason=(
        "txt_ZICstar_axis: 9.4 ft below the hull axis with Z*_IC = 1.97 ft needs Z*_DC = "
        "12.63 ft; the empty-vehicle DC (12.75 ft, IC 1.96 ft) gives 9.28 ft and the loaded DC "
        "(11.81 ft, IC 1.97 ft) 10.22 ft: the paper's two lateral numbers do not agree"
    ),
)
@pytest.mark.parametrize("convention", ["consistent", "paper"])
def test_lateral_ic_below_axis(convention):
    r = analyze_mass(load_vehicle("birotor").with_options(dc_convention=convention))
    below = {row.key: row.value for row in r.sections()["instant_centers"]}
    assert below["Z_IC_lateral_below_axis"] / FT == pytest.approx(
        published("txt_ZICstar_axis"), abs=printed_tolerance("txt_ZICstar_axis")
    )


@pytest.mark.xfail(
    strict=True,
    reason=(
        "txt_ZIC: the closed form -Z_A/(M'_x omega_theta^2) with the Appendix inputs gives "
        "62.18 ft (consistent DC) or 62.08 ft (empty-vehicle DC); 62.7 is reached only with "
        "the tail inertia also in pitch (62.83 / 62.65 ft). Agreement is 0.8 %, not the "
        "printed 0.05 ft."
    ),
)
def test_longitudinal_instant_center_printed_precision(bi):
    assert float(bi.props.Z_IC) / FT == pytest.approx(
        published("txt_ZIC"), abs=printed_tolerance("txt_ZIC")
    )


def test_longitudinal_instant_center_within_one_percent(bi, bi_paper):
    for r in (bi, bi_paper):
        assert float(r.props.Z_IC) / FT == pytest.approx(published("txt_ZIC"), rel=0.012)


@pytest.mark.xfail(
    strict=True,
    reason=(
        "txt_ZIC_envelope: 3.75 ft above the envelope needs Z_DC = 1.85 ft (empty-vehicle DC) "
        "together with Z_IC = 62.7 ft; hoverlta gets 2.98 ft (consistent) and 3.12 ft "
        "(empty-vehicle DC) because Z_IC is 62.2 / 62.1 ft (see txt_ZIC)."
    ),
)
@pytest.mark.parametrize("convention", ["consistent", "paper"])
def test_longitudinal_ic_above_envelope(convention):
    r = analyze_mass(load_vehicle("birotor").with_options(dc_convention=convention))
    above = {row.key: row.value for row in r.sections()["instant_centers"]}
    assert above["Z_IC_above_envelope"] / FT == pytest.approx(
        published("txt_ZIC_envelope"), abs=printed_tolerance("txt_ZIC_envelope")
    )


def test_same_mass_properties_for_all_configurations():
    # "All three configurations are taken to have the same inertial properties"
    results = [analyze_mass(load_vehicle(n)) for n in ("birotor", "trirotor", "quadrotor")]
    for r in results[1:]:
        np.testing.assert_allclose(r.props.mass_matrix, results[0].props.mass_matrix, rtol=0)


def test_payload_changes_mass_and_dc():
    empty = analyze_mass(load_vehicle("birotor", payload="0 lbf"))
    full = analyze_mass(load_vehicle("birotor"))
    assert float(empty.props.beta) == pytest.approx(1.0, abs=1e-12)
    assert float(empty.props.Z_A) == pytest.approx(0.0, abs=1e-6)
    assert float(empty.props.dc.Z_DC) > float(full.props.dc.Z_DC)
