"""Sweeps with the coupled 8-state model: columns equal to ``analyze`` of each variant."""

import numpy as np
import pytest

from hoverlta.analysis.hover import analyze
from hoverlta.sweeps.engine_coupled import COUPLED_COLUMNS
from hoverlta.sweeps.parse import read_sweep_text
from hoverlta.sweeps.variants import chunk_table, columns, variant_vehicle

SPEC = """
[sweep]
name = "coupled"
{flag}

[[parameters]]
name = "vehicle"
values = ["birotor", "trirotor", "quadrotor"]

[[parameters]]
name = "payload"
values = ["2000 lbf", "9000 lbf"]

[[parameters]]
name = "I_xz"
values = ["-1.5e6 slug*ft^2", "0 slug*ft^2", "0.5e6 slug*ft^2"]
"""
NAMES = [c.name for c in COUPLED_COLUMNS]


@pytest.fixture(scope="module")
def sweep():
    spec = read_sweep_text(SPEC.format(flag="coupled = true"), "c.toml")
    return spec, chunk_table(spec, 0).to_pydict()


def _roots(modes):
    out = []
    for m in modes:
        if m.mode.at_origin:
            continue
        lam = complex(m.mode.eigenvalue)
        out += [lam, lam.conjugate()] if m.mode.is_oscillatory else [lam]
    return np.array(out)


def test_coupled_columns_only_when_asked():
    spec = read_sweep_text(SPEC.format(flag=""), "c.toml")
    names = [c.name for c in columns(spec)]
    assert not any(n.startswith("coupl") for n in names)
    assert spec.coupled is False


def test_every_variant_equals_analyze_of_its_coupled_model(sweep):
    spec, t = sweep
    assert all(n in t for n in NAMES)
    checked = 0
    for i in range(spec.size):
        if not t["feasible"][i]:
            assert all(t[n][i] is None for n in NAMES)
            continue
        a = analyze(variant_vehicle(spec, i))
        named = {m.mode.name: m.mode for m in a.coupled_modes}
        for slot, name in (("pitch", "pitch oscillation"), ("roll", "roll-sway oscillation")):
            m = named[name]
            assert t[f"coupled_{slot}_damping_ratio"][i] == pytest.approx(
                m.damping_ratio, rel=1e-9, abs=1e-12
            )
            assert t[f"coupled_{slot}_period"][i] == pytest.approx(m.period, rel=1e-9)
        coupled, paper = _roots(a.coupled_modes), _roots(a.modes)
        assert t["coupled_max_real"][i] == pytest.approx(coupled.real.max(), rel=1e-7,
                                                         abs=1e-12)  # fmt: skip
        shift = np.abs(coupled[:, None] - paper[None, :]).min(axis=1).max()
        assert t["coupling_shift"][i] == pytest.approx(shift, rel=1e-6, abs=1e-12)
        checked += 1
    assert checked >= 15


def test_a_product_of_inertia_moves_the_roots_away_from_the_papers(sweep):
    """The paper's models drop I_xz; a large one must shift the coupled roots more."""
    spec, t = sweep
    by = {}
    for i in range(spec.size):
        v = variant_vehicle(spec, i)
        if t["feasible"][i]:
            by[(v.name, round(v.payload_mass), round(v.I_xz / 1e5))] = t["coupling_shift"][i]
    pairs = [(by[k], by[(k[0], k[1], 0)]) for k in by if k[2] == -20 and (k[0], k[1], 0) in by]
    assert len(pairs) >= 5
    for large, none in pairs:
        assert large > 3 * none
