"""Mass properties, dynamic center, springs and instant centers (Eqs. 3-7)."""

import numpy as np
import pytest

from hoverlta.analysis.mass import analyze_mass
from hoverlta.core.dynamic_center import dynamic_center_transform, transformed_mass_matrix
from hoverlta.core.mass_matrix import mass_matrix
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
    assert float(p.X_DC) == pytest.approx(XBs * (MAy + MAT) / My, rel=1e-12)
    assert float(p.Z_DC) == pytest.approx(24 * FT * MAx / Mx, rel=1e-12)
    assert float(p.X_DC_lateral) == pytest.approx(XBs * (MAy + MAT) / My, rel=1e-12)
    assert float(p.Z_DC_lateral) == pytest.approx(24 * FT * (MAy + MAT) / My, rel=1e-12)


def test_primed_inertias_closed_forms(bi):
    p = bi.props
    ZB, lT = 24 * FT, 136 * FT
    Iyy = (9.446e6 + 7.55e6) * SLUGFT2 + 152 * SLUG * ZB**2 + 180 * SLUG * lT**2
    Ixx = (0.448e6 + 0.212e6) * SLUGFT2 + (1889 + 180) * SLUG * ZB**2
    assert float(p.I_yy) == pytest.approx(Iyy, rel=1e-12)
    assert float(p.I_xx) == pytest.approx(Ixx, rel=1e-12)
    dc = p
    assert float(p.I_yy_DC) == pytest.approx(
        Iyy - float(p.M_x) * float(dc.Z_DC) ** 2 - float(p.M_z) * float(dc.X_DC) ** 2, rel=1e-12
    )
    assert float(p.I_xx_DC) == pytest.approx(
        Ixx - float(p.M_y) * float(dc.Z_DC_lateral) ** 2, rel=1e-12
    )


def test_dc_transformation_removes_all_acceleration_coupling(bi):
    m = transformed_mass_matrix(bi.mass_matrix, bi.props.dc_transform)
    scale = np.max(np.abs(bi.mass_matrix))
    assert np.max(np.abs(m[:3, 3:])) < 1e-12 * scale
    assert np.max(np.abs(m[3:, :3])) < 1e-12 * scale
    # and the original matrix is coupled (the test could fail)
    assert np.max(np.abs(bi.mass_matrix[:3, 3:])) > 1e3


def _random_inputs(rng, n):
    def planar(lo, hi):
        r = rng.uniform(lo, hi, (n, 3))
        r[:, 1] = 0.0  # in the plane of symmetry
        return r

    return dict(
        mass=rng.uniform(1e3, 1e5, n),
        I_xx=rng.uniform(1e5, 1e7, n),
        I_yy=rng.uniform(1e6, 1e8, n),
        I_zz=rng.uniform(1e6, 1e8, n),
        I_xz=rng.uniform(-1e5, 1e5, n),
        r_B=planar(-10, 10),
        r_A=planar(-10, 10),  # the hull's added-mass centre, apart from the CB
        hull_added_mass=rng.uniform(0, 3e4, (n, 3)),
        hull_added_inertia=rng.uniform(0, 1e7, (n, 3)),
        r_T=planar(-60, 0),
        tail_added_mass=rng.uniform(0, 3e3, (n, 3)),
        tail_added_inertia=rng.uniform(0, 1e6, (n, 3)),
    )


def _matrix(inputs):
    """The general 6x6 of the same inputs (the CB does not enter the mass matrix)."""
    return mass_matrix(**{k: v for k, v in inputs.items() if k != "r_B"})


@pytest.mark.parametrize("convention", ["consistent", "paper"])
def test_closed_forms_equal_the_general_6x6_formulation(convention):
    """Two methods: the closed-form primed masses, DCs and DC inertias against the
    entries of the general 6x6 matrix and its DC transform (linear solve)."""
    rng = np.random.default_rng(7)
    n = 200
    inputs = _random_inputs(rng, n)
    empty = inputs["mass"] * rng.uniform(0.3, 1.0, n)
    p = mass_properties(
        **inputs, empty_mass=empty, buoyancy=rng.uniform(1e4, 1e6, n), dc_convention=convention
    )
    m6 = _matrix(inputs)
    position = None if convention == "consistent" else _matrix({**inputs, "mass": empty})
    t, j = dynamic_center_transform(m6, position)
    for got, want in (
        (p.M_x, m6[:, 0, 0]), (p.M_y, m6[:, 1, 1]), (p.M_z, m6[:, 2, 2]),
        (p.I_xx, m6[:, 3, 3]), (p.I_yy, m6[:, 4, 4]), (p.I_zz, m6[:, 5, 5]),
        (p.I_xz, -m6[:, 3, 5]), (p.I_xx_DC, j[:, 0, 0]), (p.I_yy_DC, j[:, 1, 1]),
        (p.I_zz_DC, j[:, 2, 2]),
    ):  # fmt: skip
        np.testing.assert_allclose(got, want, rtol=1e-12)
    np.testing.assert_allclose(p.I_xz_DC, -j[:, 0, 2], rtol=1e-9, atol=1e-12 * np.abs(j).max())
    np.testing.assert_allclose(p.dc_transform, t, rtol=1e-12, atol=1e-14 * np.abs(t).max())
    np.testing.assert_array_equal(t != 0, p.dc_transform != 0)  # the same four entries


def test_random_geometries_decouple():
    rng = np.random.default_rng(7)
    n = 200
    inputs = _random_inputs(rng, n)
    props = mass_properties(
        **inputs, empty_mass=rng.uniform(1e3, 1e5, n), buoyancy=rng.uniform(1e4, 1e6, n)
    )
    m6 = _matrix(inputs)
    m = transformed_mass_matrix(m6, props.dc_transform)
    scale = np.max(np.abs(m6), axis=(-1, -2))
    assert np.all(np.max(np.abs(m[:, :3, 3:]), axis=(-1, -2)) < 1e-11 * scale)
    # kinetic energy is invariant under the change of coordinates
    nu = rng.normal(size=(n, 6))
    p_mat = np.tile(np.eye(6), (n, 1, 1))
    p_mat[:, :3, 3:] = props.dc_transform
    nu_dc = np.einsum("nij,nj->ni", p_mat, nu)
    e_cg = np.einsum("ni,nij,nj->n", nu, m6, nu)
    e_dc = np.einsum("ni,nij,nj->n", nu_dc, m, nu_dc)
    np.testing.assert_allclose(e_dc, e_cg, rtol=1e-10)


def test_off_the_plane_of_symmetry_is_refused():
    z3 = np.zeros(3)
    with pytest.raises(ValueError, match="plane of symmetry"):
        mass_properties(mass=1e4, empty_mass=1e4, buoyancy=9e4, I_xx=1e6, I_yy=2e6, I_zz=2e6,
                        I_xz=0.0, r_B=[1.0, 0.5, -5.0], hull_added_mass=z3,
                        hull_added_inertia=z3, r_T=[-20.0, 0, -5.0], tail_added_mass=z3,
                        tail_added_inertia=z3)  # fmt: skip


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
    assert np.all(p.dc_transform == 0.0)
    assert float(p.I_yy_DC) == 2e6


def test_spring_includes_pendulum_term(bi):
    p = bi.props
    FB, ZB = 58700 * LBF, 24 * FT
    expected = FB * ZB - float(p.Z_A) * float(p.Z_DC)
    assert float(p.pitch_stiffness) == pytest.approx(expected, rel=1e-12)
    zs = float(p.Z_DC_lateral)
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
        np.testing.assert_allclose(r.mass_matrix, results[0].mass_matrix, rtol=0)


def test_payload_changes_mass_and_dc():
    empty = analyze_mass(load_vehicle("birotor", payload="0 lbf"))
    full = analyze_mass(load_vehicle("birotor"))
    assert float(empty.props.beta) == pytest.approx(1.0, abs=1e-12)
    assert float(empty.props.Z_A) == pytest.approx(0.0, abs=1e-6)
    assert float(empty.props.Z_DC) > float(full.props.Z_DC)


def test_mass_result_of_an_analysis_equals_analyze_mass():
    """report builds its mass tables from the hover analysis' mass properties: the same
    JSON as hoverlta mass to rounding."""
    from hoverlta.analysis.hover import analyze
    from hoverlta.analysis.mass import mass_result

    for name in ("birotor", "trirotor"):
        v = load_vehicle(name)
        a, b = mass_result(v, analyze(v).props).to_dict(), analyze_mass(v).to_dict()
        assert a.keys() == b.keys()
        for section in ("totals", "primed", "dynamic_center", "springs", "instant_centers"):
            for key, value in b[section].items():
                assert a[section][key] == pytest.approx(value, rel=1e-12, abs=1e-9), key
