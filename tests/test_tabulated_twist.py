"""Tabulated blade twist through the whole vehicle: analyze and sweeps.

A table that samples a linear law is that law (interpolation is exact on a
straight line), so a vehicle with ``twist_law = "tabulated"`` and such a table
must give the same trim, derivatives and modes as the same vehicle with
``twist_law = "linear"``; and a sweep of it must equal ``analyze`` of each
variant. (Regression: the trim root finder indexed the table's shared stations
per rotor, so any vehicle with more rotors than table stations failed.)
"""

import re

import pytest

from hoverlta.analysis.hover import analyze
from hoverlta.model.loader import bundled_text, read_vehicle_text
from hoverlta.sweeps.parse import read_sweep_text
from hoverlta.sweeps.variants import chunk_table, variant_vehicle
from test_sweep_engine import _row, check_against_analyze

TWIST_LINE = r'^twist = "6\.5 deg".*$'


def _quad(law: str) -> str:
    text = bundled_text("quadrotor").replace('twist_law = "hyperbolic"', f'twist_law = "{law}"')
    if law == "linear":
        return re.sub(TWIST_LINE, 'twist = "-10 deg"', text, flags=re.M)
    table = 'twist_table = [[0.0, "0 deg"], [0.5, "-5 deg"], [1.0, "-10 deg"]]'
    return re.sub(TWIST_LINE, table, text, flags=re.M)


def test_a_linear_table_is_the_linear_law_for_a_four_rotor_vehicle():
    tab = analyze(read_vehicle_text(_quad("tabulated"), "tab.toml"))  # 4 rotors, 3 stations
    lin = analyze(read_vehicle_text(_quad("linear"), "lin.toml"))
    for a, b in zip(tab.trim(), lin.trim(), strict=True):
        assert a["collective"] == pytest.approx(b["collective"], rel=1e-9, abs=1e-12)
        assert a["thrust"] == pytest.approx(b["thrust"], rel=1e-12)
    d_tab, d_lin = tab.derivatives(), lin.derivatives()
    assert d_tab.keys() == d_lin.keys()
    for k in d_lin:
        assert d_tab[k] == pytest.approx(d_lin[k], rel=1e-7, abs=1e-12), k
    for m_tab, m_lin in zip(tab.modes, lin.modes, strict=True):
        assert complex(m_tab.mode.eigenvalue) == pytest.approx(complex(m_lin.mode.eigenvalue),
                                                               rel=1e-7, abs=1e-12)  # fmt: skip


def test_a_sweep_of_a_tabulated_vehicle_equals_analyze(tmp_path):
    (tmp_path / "tab.toml").write_text(_quad("tabulated"))
    spec = read_sweep_text(
        '[sweep]\nname = "tab"\nbase = "tab.toml"\n\n[[parameters]]\nname = "payload"\n'
        'values = ["2000 lbf", "8000 lbf", "12000 lbf"]\n\n[[parameters]]\nname = "rotor.z"\n'
        'values = ["5 ft", "10 ft"]\n',
        str(tmp_path / "s.toml"),
        base_dir=tmp_path,
    )
    table = chunk_table(spec, 0)
    assert table.num_rows == 6
    assert all(table.column("feasible").to_pylist())
    for i in range(6):
        check_against_analyze(_row(table, i), variant_vehicle(spec, i))
