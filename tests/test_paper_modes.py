"""The paper's models' modes (core.paper_modes) against the general eigenvector method."""

import numpy as np
import pytest

from hoverlta.analysis.hover import analyze
from hoverlta.core.modes import classify_modes, eigen_decomposition
from hoverlta.core.paper_modes import axis_mode_list
from hoverlta.model.loader import load_vehicle


def _vehicles():
    rng = np.random.default_rng(9)
    out = []
    for name in ("birotor", "trirotor", "quadrotor"):
        v = load_vehicle(name)
        out += [v, v.with_options(Z_B=0.05), v.with_options(Z_B=-0.5)]  # overdamped, unstable
        for _ in range(4):
            out.append(v.with_options(Z_B=v.Z_B * rng.uniform(0.2, 2.0),
                                      payload_mass=rng.uniform(0.0, 4500.0)))  # fmt: skip
    return out


@pytest.mark.parametrize("index", range(21))
def test_residue_modes_equal_the_eigenvector_method(index):
    """Two methods: names, dominant states, participations, eigenvalues and eigenvectors
    of the residue kernel against LAPACK eigenvectors and |V W| participation."""
    a = analyze(_vehicles()[index])
    for axis, am in a.paper_modes.items():
        a4, _ = a.state_space(axis)
        ours = axis_mode_list(am, a4)
        lam, vec = eigen_decomposition(a4)
        ref = classify_modes(lam, vec, axis=axis, A=a4)
        assert [m.name for m in ours] == [m.name for m in ref]
        assert [m.dominant_state for m in ours] == [m.dominant_state for m in ref]
        scale = max(abs(m.eigenvalue) for m in ref)
        for m, r in zip(ours, ref, strict=True):
            assert abs(m.eigenvalue - r.eigenvalue) <= 1e-12 * scale
            for k, p in r.participation.items():
                assert m.participation[k] == pytest.approx(p, abs=1e-9)
            np.testing.assert_allclose(m.eigenvector, r.eigenvector, atol=1e-8)


def test_batch_names_use_the_general_method_where_residues_are_undefined():
    """CB at the CG (no attitude spring: a second root at the origin) in a batch with
    regular vehicles: the batch's codes from the derivative columns, as a sweep computes
    them, name each vehicle's modes as the general eigenvector method and analyze do
    (the birotor's longitudinal axis: 'heave, surge, pitch, pitch', where the residue
    rule alone gave 'heave, pitch, surge, pitch')."""
    from hoverlta.analysis.batch import vehicle_arrays
    from hoverlta.core.hover import evaluate
    from hoverlta.core.paper_modes import mode_names_of_codes, paper_modes
    from hoverlta.core.vehicle_arrays import VariantBlock

    vehicles = []
    for name in ("birotor", "trirotor", "quadrotor"):
        v = load_vehicle(name)
        vehicles += [v, v.with_options(Z_B=0.0, X_B=0.0)]
    batch = evaluate(VariantBlock(vehicle_arrays(vehicles), slice(0, len(vehicles))))
    ok = np.ones(len(vehicles), dtype=bool)
    columns = {k: np.array(x, dtype=float) for k, x in batch.model.derivatives().items()}
    modes = paper_modes(columns, ok)
    for axis, am in modes.items():
        names = mode_names_of_codes(am.codes, axis)
        # longitudinal: no pitch spring, a second root at 0; lateral: roots away from 0
        assert list(am.general) == [False, axis == "longitudinal"] * 3
        for i, v in enumerate(vehicles):
            a4, _ = analyze(v).state_space(axis)
            lam, vec = eigen_decomposition(a4)
            ref = [m.name for m in classify_modes(lam, vec, axis=axis, A=a4)]
            assert names[i] == ", ".join(ref), (v.name, axis)
            assert [m.mode.name for m in analyze(v).modes if m.axis == axis] == ref


def test_sweep_names_equal_analyze_with_the_cb_at_the_cg():
    """The user-visible symptom, end to end: a sweep row's mode names of the birotor with
    its CB at the CG (two roots at the origin) are analyze's."""
    from hoverlta.analysis.batch import vehicle_arrays
    from hoverlta.sweeps.engine import evaluate_sweep

    v = load_vehicle("birotor").with_options(Z_B=0.0, X_B=0.0)
    res = evaluate_sweep(vehicle_arrays([load_vehicle("birotor"), v]))
    modes = analyze(v).modes
    for key, axis in (("lon_modes", "longitudinal"), ("lat_modes", "lateral")):
        names = ", ".join(m.mode.name for m in modes if m.axis == axis)
        assert res.valid[key][1] and res.columns[key][1] == names
    assert res.columns["lon_modes"][1] == "heave, surge, pitch, pitch"
