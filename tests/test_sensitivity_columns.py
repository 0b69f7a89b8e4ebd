"""Control sensitivities written straight into a sweep's columns (issue 13, speed).

:func:`hoverlta.core.mixing.write_sensitivities` (the sweep engine's path),
:func:`~hoverlta.core.mixing.sensitivity_table` (``analyze``'s) and
:func:`~hoverlta.core.mixing.sensitivities` run one kernel over all mixings; here they
are checked against each other, against a numpy rounding-noise rule written out in the
test, in both kernel modes bit for bit, and the engine's columns against the kernel.
"""

from __future__ import annotations

import numpy as np
import pytest

from hoverlta.analysis.hover import analyze
from hoverlta.core.hover import evaluate
from hoverlta.core.linear_model import ACCELERATIONS
from hoverlta.core.mixing import (
    MIXINGS,
    ROUNDING_RTOL,
    accelerations,
    sensitivities,
    sensitivity_table,
    weights_mixing,
    write_sensitivities,
)
from hoverlta.core.vehicle_arrays import VariantBlock
from hoverlta.model.loader import load_vehicle
from hoverlta.sweeps.engine import evaluate_sweep
from hoverlta.sweeps.variants import chunk_arrays
from kernel_modes import in_mode, same_bits

N = 1300


@pytest.fixture(scope="module")
def batch():
    """Quadrotor variants: payload, CB height and rotor height (B = 1300)."""
    rng = np.random.default_rng(7)
    values = {"payload": rng.uniform(0.0, 4500.0, N), "Z_B": rng.uniform(-3.0, 12.0, N),
              "rotor.z": rng.uniform(-2.0, 6.0, N)}  # fmt: skip
    a = chunk_arrays(load_vehicle("quadrotor"), values, N)
    with np.errstate(all="ignore"):
        return evaluate(VariantBlock(a, slice(0, N)))


def _mixings(h):
    """The Table 2 mixings and two per-rotor mixings of a file (one with both cyclics)."""
    rng = np.random.default_rng(1)
    n = h.model.controls.thrust.shape[0]
    user = {"random": rng.normal(0.0, 1.0, (n, 3)), "pitch": np.tile([0.0, 1.0, 0.0], (n, 1))}
    return {**h.mixings, **{k: weights_mixing(w) for k, w in user.items()}}


def _numpy_clean(acc: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Independent rule: entries at or below ROUNDING_RTOL of the vehicle's largest |a|
    are 0 (numpy.max propagates a NaN: then nothing is cleaned)."""
    stacked = np.stack(list(acc.values()))
    top = np.max(np.abs(stacked), axis=0)
    with np.errstate(invalid="ignore"):
        out = np.where(np.abs(stacked) <= ROUNDING_RTOL * top, 0.0, stacked)
    return dict(zip(acc, out, strict=True))


def test_clean_in_the_kernel_equals_the_numpy_rule(batch):
    for name, m in _mixings(batch).items():
        raw = accelerations(batch.model.controls, m)
        cleaned = accelerations(batch.model.controls, m, clean=True)
        ref = _numpy_clean(raw)
        assert cleaned.keys() == ref.keys()
        assert all(same_bits(cleaned[k], ref[k]) for k in ref), name
        if name == "geared_collective":  # its pitch terms cancel: noise that was cleaned
            assert np.any((raw["q_dot"] != 0) & (cleaned["q_dot"] == 0))


def test_write_sensitivities_at_an_offset_both_modes(monkeypatch, batch):
    """Into rows of a wider table from column ``start``: the values of ``sensitivities``,
    bit for bit in both modes, 0 in the rows of accelerations a mixing does not produce;
    the other entries of the table stay as they were."""
    mix = _mixings(batch)
    names = list(mix)
    c = batch.model.controls
    ref = sensitivities(c, mix)
    start, width = 300, N + 700
    rows = np.arange(6 * len(names), dtype=np.int64).reshape(len(names), 6)[:, ::-1] + 3
    rows = np.ascontiguousarray(rows)

    def run():
        table = np.full((6 * len(names) + 5, width), 7.25)
        produced = write_sensitivities(c, list(mix.values()), table, rows, start)
        return table, produced

    py, nb = in_mode(monkeypatch, "never", run), in_mode(monkeypatch, "always", run)
    assert same_bits(py[0], nb[0]) and same_bits(py[1], nb[1])
    table, produced = nb
    touched = np.zeros(table.shape, dtype=bool)
    for i, name in enumerate(names):
        assert [k for k, p in zip(ACCELERATIONS, produced[i], strict=True) if p] == list(ref[name])
        for j, k in enumerate(ACCELERATIONS):
            got = table[rows[i, j], start : start + N]
            assert same_bits(got, ref[name][k]) if produced[i, j] else np.all(got == 0.0)
            touched[rows[i, j], start : start + N] = True
    assert np.all(table[~touched] == 7.25)


def test_sensitivity_table_zero_where_not_produced_and_one_vehicle(batch):
    mix = _mixings(batch)
    table = sensitivity_table(batch.model.controls, list(mix.values()))
    ref = sensitivities(batch.model.controls, mix)
    assert table.shape == (len(mix), 6, N)
    for i, name in enumerate(mix):
        for j, k in enumerate(ACCELERATIONS):
            assert same_bits(table[i, j], ref[name][k]) if k in ref[name] else np.all(
                table[i, j] == 0.0)
    assert sensitivity_table(batch.model.controls, []).shape == (0, 6, N)
    # analyze of one vehicle: its control sensitivity is the batch's row of that vehicle
    v = load_vehicle("trirotor")
    a = analyze(v)
    b = a.batch
    got = a.control_sensitivity()
    one = sensitivities(b.model.controls, b.mixings)
    for name in MIXINGS:
        if not bool(b.mixings[name].available.ravel()[0]):
            assert got[name] is None
            continue
        assert got[name] == {k: float(one[name][k][0]) if k in one[name] else 0.0
                             for k in ACCELERATIONS}  # fmt: skip


def test_write_sensitivities_refuses_bad_rows(batch):
    c = batch.model.controls
    m = [batch.mixings["collective"]]
    table = np.zeros((12, N))
    for rows in (np.zeros((1, 6)), np.array([[0, 1, 2, 3, 4, 12]]), np.array([[0, 1, 2, 3, 4, -1]]),
                 np.arange(12).reshape(2, 6)):  # fmt: skip
        with pytest.raises(ValueError, match="dest_rows"):
            write_sensitivities(c, m, table, rows)
    with pytest.raises(ValueError, match="fit"):
        write_sensitivities(c, m, table, np.arange(6).reshape(1, 6), start=1)
    with pytest.raises(ValueError, match="C-contiguous"):
        write_sensitivities(c, m, np.zeros((N, 12)).T, np.arange(6).reshape(1, 6))


def test_engine_columns_are_the_kernels_and_margin_in_place():
    """The engine's sensitivity columns over several blocks (BLOCK 8192 < N) equal
    ``sensitivities`` of one batch of all variants; the thrust margin is the trimmed
    maximum minus the rotor load where valid."""
    rng = np.random.default_rng(4)
    n = 9000
    values = {"payload": rng.uniform(0.0, 4500.0, n), "Z_B": rng.uniform(-3.0, 12.0, n)}
    base = load_vehicle("quadrotor")
    mixings = {"yaw": rng.normal(0.0, 1.0, (4, 3))}
    res = evaluate_sweep(chunk_arrays(base, values, n), mixings=mixings, max_thrust=True,
                         rotor_tables=False)  # the direct trim, as evaluate's default
    with np.errstate(all="ignore"):
        h = evaluate(VariantBlock(chunk_arrays(base, values, n), slice(0, n)))
    ok = res.status == 0
    assert ok.sum() > n // 2
    ref = sensitivities(h.model.controls, {**h.mixings, "yaw": weights_mixing(mixings["yaw"])})
    for name in MIXINGS:
        for k, x in ref[name].items():
            col = f"{name}_{k}"
            if col in res.columns:
                v = res.valid[col]
                assert np.array_equal(v, ok & np.broadcast_to(h.mixings[name].available, n))
                assert same_bits(res.columns[col][v], x[v]), col
    for k in ACCELERATIONS:
        assert same_bits(res.columns[f"mixing.yaw.{k}"][ok], ref["yaw"][k][ok])
    v = res.valid["thrust_margin"]
    assert v.any()
    assert same_bits(res.columns["thrust_margin"][v],
                     res.columns["max_thrust_trimmed"][v] - res.columns["rotor_load"][v])


def test_result_memory_reused_only_when_nothing_refers_to_it():
    """The engine reuses the last table's memory only once no result or column of it is
    alive: a column kept from a dropped result keeps its values through later sweeps."""
    from hoverlta.sweeps import engine

    base = load_vehicle("quadrotor")
    rng = np.random.default_rng(9)

    def arrays():
        return chunk_arrays(base, {"payload": rng.uniform(0.0, 4500.0, 500)}, 500)

    first = evaluate_sweep(arrays())
    kept = first.columns["mass"]
    expected = kept.copy()
    table = id(kept.base)
    del first
    second = evaluate_sweep(arrays())  # the kept column refers to the first table: new memory
    assert id(second.columns["mass"].base) != table
    assert same_bits(kept, expected)
    del kept, second
    reused = id(engine._SPARE[0])
    third = evaluate_sweep(arrays())  # nothing refers to the last table: its memory again
    assert id(third.columns["mass"].base) == reused
    before = {k: v.copy() for k, v in third.columns.items()}
    fourth = evaluate_sweep(arrays())  # the third is alive: new memory, the third unchanged
    assert id(fourth.columns["mass"].base) != reused
    assert all(same_bits(third.columns[k], v) for k, v in before.items() if v.dtype != object)


def test_nan_flags_mark_exactly_the_non_finite_accelerations(batch):
    """write_sensitivities' NaN flags (the sweep engine's overflow check of these columns)
    are set exactly where one of a mixing's cleaned accelerations is not finite: a NaN
    control column gives NaN, an infinite one makes the six 0 (as the clean did before)."""
    from dataclasses import replace

    c = batch.model.controls
    col, thrust = c.collective.copy(), c.thrust.copy()
    col[0, 0, 5] = np.nan  # w_dot of rotor 1 per unit collective, vehicle 5
    col[2, 1, 9] = np.inf  # q_dot of rotor 2, vehicle 9
    thrust[1, 11] = np.inf  # vehicle 11: the cyclics' u_dot, v_dot
    bad = replace(c, collective=col, thrust=thrust)
    mix = list(_mixings(batch).values())
    table = np.empty((6 * len(mix), N))
    rows = np.arange(6 * len(mix), dtype=np.int64).reshape(len(mix), 6)
    nan = np.empty((len(mix), N), dtype=bool)
    write_sensitivities(bad, mix, table, rows, nan=nan)
    not_finite = ~np.isfinite(table.reshape(len(mix), 6, N)).all(axis=1)
    assert np.array_equal(nan, not_finite)
    assert nan[:, 5].any() and not nan[:, [0, 1, 2, 3, 4]].any()
    # the unit collective of vehicle 9 has q_dot = inf (no weight times it): all six 0
    i = list(_mixings(batch)).index("collective")
    assert not nan[i, 9] and np.all(table[6 * i : 6 * i + 6, 9] == 0.0)
    assert nan[list(_mixings(batch)).index("pitch"), 9]  # inf times a zero weight: NaN
    with pytest.raises(ValueError, match="nan"):
        write_sensitivities(bad, mix, table, rows, nan=np.empty((len(mix), N)))
