"""The published-values data file itself, and the tolerance rule."""

import pytest

from published import printed_tolerance, published


@pytest.mark.parametrize(
    "id_, tol",
    [
        ("txt_ZIC", 0.05),
        ("t2_col_qdot_bi", 0.0005),
        ("t1_untrimmed_bi", 50.0),
        ("app_hull_volume", 0.005e6),
        ("txt_long_period", 0.5),
    ],
)
def test_printed_tolerance(id_, tol):
    assert printed_tolerance(id_) == pytest.approx(tol, rel=1e-12)


def test_known_values_are_read():
    assert published("app_ZB") == 24.0
    assert published("t2_dlatc_pdot_quad") == 3.0
