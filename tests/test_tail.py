"""Tail-fin strip theory (paper: Ref. 10 with a 3-D factor of 0.8) and its use in files."""

import re

import numpy as np
import pytest
from scipy.integrate import quad

from hoverlta.analysis.mass import analyze_mass
from hoverlta.core.tail import fin_added_mass
from hoverlta.model.loader import bundled_text, read_vehicle_text


@pytest.mark.parametrize(
    "cr, ct, s, r0", [(10.0, 4.0, 8.0, 6.0), (5.0, 5.0, 3.0, 0.0), (7.0, 0.0, 9.0, 2.5)]
)
def test_closed_form_against_quadrature(cr, ct, s, r0):
    rho, k3 = 1.225, 0.8

    def chord(r):
        return cr + (ct - cr) * (r - r0) / s

    m = quad(lambda r: np.pi * rho / 4 * chord(r) ** 2, r0, r0 + s)[0] * k3
    i = quad(lambda r: np.pi * rho / 4 * chord(r) ** 2 * r**2, r0, r0 + s)[0] * k3
    f = fin_added_mass(cr, ct, s, r0, rho, k3)
    assert float(f.added_mass) == pytest.approx(m, rel=1e-12)
    assert float(f.roll_inertia) == pytest.approx(i, rel=1e-12)


def test_flat_plate_limit():
    # a rectangular fin of chord c and span s: pi rho c^2 / 4 * s, no 3-D factor
    f = fin_added_mass(2.0, 2.0, 5.0, 0.0, 1.0, 1.0)
    assert float(f.added_mass) == pytest.approx(np.pi * 4 / 4 * 5)


def test_vehicle_file_with_fins_computes_the_tail():
    text = bundled_text("birotor")
    text = re.sub(r'^added_mass = "180 slug".*$', "", text, flags=re.M)
    text = re.sub(r"^added_inertia.*$", "", text, flags=re.M)
    text = text.replace(
        "[rotor_defaults]",
        '[tail.fins]\nroot_chord = "40 ft"\ntip_chord = "20 ft"\nspan = "25 ft"\n\n'
        "[rotor_defaults]",
    )
    r = analyze_mass(read_vehicle_text(text))
    rows = {row.key: row for row in r.sections()["added_mass"]}
    assert rows["M_AT"].given is None and rows["M_AT"].note == "computed"
    assert rows["M_AT"].computed == rows["M_AT"].value
    # the hull's Appendix values are given; Lamb's are shown beside them (app_MAx: 152 slug)
    assert rows["M_Ax"].given / 14.593902937206364 == pytest.approx(152, rel=1e-12)
    assert rows["M_Ax"].computed / 14.593902937206364 == pytest.approx(150.42, abs=0.01)
    # order of the paper's 180 slug for fins of this size
    assert 50 < rows["M_AT"].value / 14.593902937206364 < 500
    assert rows["I_T_roll"].value > 0
