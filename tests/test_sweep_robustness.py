"""Sweeps given hostile or extreme input, run as a user runs them (issue 12).

Each test writes a sweep file, runs ``hoverlta sweep`` (in-process, through
the CLI) and looks at what a user sees: the exit code, the message with its
field path, and the results file (never inf or NaN, a reason for every
invalid variant, nothing left behind).
"""

from __future__ import annotations

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv
import pyarrow.parquet as pq
import pytest
from scipy.stats import truncnorm
from typer.testing import CliRunner

from hoverlta.cli.main import app
from hoverlta.core.hover import NOT_FINITE, REASONS
from hoverlta.model.loader import load_vehicle
from hoverlta.sweeps.engine import evaluate_sweep
from hoverlta.sweeps.parse import read_sweep_text
from hoverlta.sweeps.variants import _uniforms, chunk_arrays, parameter_values
from published import FT


def _sweep_text(parameters: str, sweep: str = "", base: str = 'base = "quadrotor"') -> str:
    return f'[sweep]\nname = "robustness"\n{base}\n{sweep}\n{parameters}\n'


def _run(tmp_path, text: str, *args: str, name: str = "s.toml", out: str = "r.parquet"):
    spec = tmp_path / name
    spec.write_text(text)
    r = CliRunner().invoke(
        app, ["sweep", str(spec), "--out", str(tmp_path / out), "--no-progress", *args]
    )
    return r


def _assert_clean(table: pa.Table) -> None:
    """No inf or NaN anywhere; every invalid variant has a reason, every feasible one none."""
    for name in table.column_names:
        col = table.column(name)
        if pa.types.is_floating(col.type):
            values = col.drop_null().to_numpy()
            assert np.all(np.isfinite(values)), name
    feasible = np.asarray(table.column("feasible").to_pylist())
    reason = table.column("reason").to_pylist()
    assert all((r is None) == bool(f) for r, f in zip(reason, feasible, strict=True))


# --------------------------------------------------------------------------- 1. overflow


def test_truncated_normal_far_in_a_tail_gives_its_draws(tmp_path):
    """low 40 standard deviations above the mean (and a moderate case): every draw is the
    truncated normal's inverse CDF of its uniform number (scipy's truncnorm as the second
    method), finite, inside the truncation, and the variants are computed."""
    for low_sd, high_sd in ((40.0, None), (1.5, 3.0), (-2.0, None)):
        high = f'high = "{20 + high_sd} ft"\n' if high_sd is not None else ""
        par = (f'[[parameters]]\nname = "Z_B"\ndistribution = "normal"\nmean = "20 ft"\n'
               f'std = "1 ft"\nlow = "{20 + low_sd} ft"\n{high}')  # fmt: skip
        text = _sweep_text(par, "samples = 300\nseed = 3")
        spec = read_sweep_text(text)
        z = parameter_values(spec, 0, spec.size)["Z_B"] / FT - 20.0
        u = _uniforms(spec.seed, "Z_B", 0, spec.size)
        b = np.inf if high_sd is None else high_sd
        np.testing.assert_allclose(truncnorm.cdf(z, low_sd, b), u, rtol=1e-9, atol=1e-12)
        assert np.all(np.isfinite(z)) and z.min() >= low_sd and z.max() <= b
    r = _run(tmp_path, text)
    assert r.exit_code == 0, r.output
    t = pq.read_table(tmp_path / "r.parquet")
    _assert_clean(t)
    assert t.num_rows == 300


def test_numbers_that_overflow_make_invalid_variants_with_a_reason():
    """Inputs no file can give (1e300 kg) through the engine: the variant is kept, invalid,
    with the overflow reason and no figures; its neighbours are unaffected."""
    base = load_vehicle("quadrotor")
    values = {
        "payload": np.array([0.0, 1000.0, 1e-300]),
        "Z_B": np.array([1e306, 7.0, 7.0]),
        "I_yy": np.array([1e-300, 1e7, 1e7]),
    }
    for coupled in (False, True):
        res = evaluate_sweep(chunk_arrays(base, values, 3), coupled=coupled)
        assert res.status[0] == NOT_FINITE and res.reason[0] == REASONS[NOT_FINITE]
        assert not any(v[0] for v in res.valid.values())
        assert res.feasible[1] and res.feasible[2]
        for name, v in res.columns.items():
            if v.dtype != object:
                assert np.all(np.isfinite(v[res.valid[name]])), name


def test_extreme_accepted_values_give_finite_results_or_reasons(tmp_path):
    """Values at the edge of what a file accepts, for many parameters at once (coupled model
    too): the sweep completes, and the results hold no inf or NaN."""
    par = "".join(
        f'[[parameters]]\nname = "{name}"\nvalues = [{values}]\n'
        for name, values in (
            ("payload", '"0 lbf", "1e99 lbf"'),
            ("Z_B", '"-9e99 ft", "1e-99 ft", "24 ft"'),
            ("hull_scale", "1e-30, 1.0, 1e30"),
            ("rotor.rotor_speed", '"1e-90 rpm", "200 rpm", "1e90 rpm"'),
            ("rotor.lift_slope", '"1e-50 1/rad", "5.7 1/rad", "1e50 1/rad"'),
        )
    )
    r = _run(tmp_path, _sweep_text(par, "coupled = true"))
    assert r.exit_code == 0, r.output
    t = pq.read_table(tmp_path / "r.parquet")
    assert t.num_rows == 2 * 3 * 3 * 3 * 3
    _assert_clean(t)
    assert any(t.column("feasible").to_pylist())


def test_log_grid_over_many_decades(tmp_path):
    """A logarithmic grid whose ratio overflows a float (1e-300 to 1e300 lbf) is never inf:
    refused with its field path (beyond the largest value a file may give) or computed
    without inf; a wide grid inside the range is geometric with exact ends."""
    par = ('[[parameters]]\nname = "payload"\nstart = "1e-300 lbf"\nstop = "1e300 lbf"\n'
           'num = 20\nspacing = "log"\n')  # fmt: skip
    r = _run(tmp_path, _sweep_text(par))
    assert "Traceback" not in r.output and "internal error" not in r.output
    if r.exit_code == 2:
        assert "parameters[0].stop" in r.output
    else:
        assert r.exit_code == 0, r.output
        _assert_clean(pq.read_table(tmp_path / "r.parquet"))
    par = par.replace("1e-300", "1e-90").replace("1e300", "1e90")
    spec = read_sweep_text(_sweep_text(par))
    v = parameter_values(spec, 0, spec.size)["payload"]
    lbf = 0.45359237
    assert v[0] == pytest.approx(1e-90 * lbf, rel=1e-15)
    assert v[-1] == pytest.approx(1e90 * lbf, rel=1e-15)
    np.testing.assert_allclose(np.diff(np.log10(v)), 180 / 19, rtol=1e-12)
    r = _run(tmp_path, _sweep_text(par), out="wide.parquet")
    assert r.exit_code == 0, r.output
    _assert_clean(pq.read_table(tmp_path / "wide.parquet"))


BAD_DISTRIBUTIONS = [
    ('distribution = "lognormal"\nmedian = "1e6 slug*ft^2"\nsigma = inf', "sigma", "finite"),
    ('distribution = "lognormal"\nmedian = "1e6 slug*ft^2"\nsigma = nan', "sigma", "finite"),
    ('distribution = "lognormal"\nmedian = "1e6 slug*ft^2"\nsigma = -0.5', "sigma", "zero"),
    ('distribution = "lognormal"\nmedian = "1e6 slug*ft^2"\nsigma = "0.5"', "sigma", "number"),
    ('distribution = "lognormal"\nmedian = "1e6 slug*ft^2"\nsigma = 400', "sigma", "1e+100"),
    ('distribution = "normal"\nmean = "1e6 slug*ft^2"\nstd = "-1 slug*ft^2"', "std", "zero"),
    ('distribution = "normal"\nmean = "1e6 slug*ft^2"\nstd = "1e99 slug*ft^2"', "std", "1e+100"),
    ('distribution = "uniform"\nlow = "1 slug*ft^2"\nhigh = "inf slug*ft^2"', "high", ""),
]


@pytest.mark.parametrize("dist,field,words", BAD_DISTRIBUTIONS)
def test_distribution_arguments_that_make_no_sense_are_refused(dist, field, words, tmp_path):
    par = f'[[parameters]]\nname = "I_yy"\n{dist}\n'
    r = _run(tmp_path, _sweep_text(par, "samples = 10"))
    assert r.exit_code == 2, r.output
    assert f"parameters[0].{field}" in r.output and words in r.output, r.output
    assert "Traceback" not in r.output and not (tmp_path / "r.parquet").exists()


# --------------------------------------------------------------------------- 2. strictness

LOOSE = [
    ('max_thrust = "yes"', "", "sweep.max_thrust", "true or false"),
    ('coupled = "true"', "", "sweep.coupled", "true or false"),
    ("coupled = 1", "", "sweep.coupled", "true or false"),
    ("seed = true", "", "sweep.seed", "whole number"),
    ("seed = 1.5", "", "sweep.seed", "whole number"),
    ('chunk_size = "100"', "", "sweep.chunk_size", "whole number"),
    ("chunk_size = 100.0", "", "sweep.chunk_size", "whole number"),
    ("chunk_size = 99999999999999", "", "sweep.chunk_size", "at most"),
    ("description = 5", "", "sweep.description", "text"),
    ("", "num = true", "parameters[0].num", "whole number"),
    ("", "num = 3.0", "parameters[0].num", "whole number"),
    ("", 'num = "3"', "parameters[0].num", "whole number"),
    ("", "num = 1e9", "parameters[0].num", "whole number"),
    ("", "num = 10000000000000", "parameters[0].num", "at most"),
    ("", "num = 3\nstart = true", "parameters[0].start", "with its unit"),
]


@pytest.mark.parametrize("sweep,grid,path,words", LOOSE)
def test_sweep_file_values_are_not_coerced(sweep, grid, path, words, tmp_path):
    """What a vehicle file refuses (a flag for a number, a text for a flag), a sweep file
    refuses too, with the field path; nothing is read as something else."""
    fields = {"num": "num = 3", "start": 'start = "0 lbf"'}
    for line in grid.splitlines():
        fields[line.split("=")[0].strip()] = line
    par = ('[[parameters]]\nname = "payload"\nstop = "1000 lbf"\n'
           + "\n".join(fields.values()) + "\n")  # fmt: skip
    r = _run(tmp_path, _sweep_text(par, sweep))
    assert r.exit_code == 2, r.output
    assert path in r.output and words in r.output, r.output
    assert "Traceback" not in r.output


def test_vehicle_files_refuse_the_same_loose_values(tmp_path):
    """The second half of one strictness: the vehicle file refuses a flag for a count."""
    from hoverlta.model.loader import bundled_text

    text = bundled_text("quadrotor")
    assert "blades = 3" in text
    (tmp_path / "v.toml").write_text(text.replace("blades = 3", "blades = true", 1))
    r = CliRunner().invoke(app, ["mass", str(tmp_path / "v.toml")])
    assert r.exit_code == 2 and "blades" in r.output and "whole number" in r.output, r.output


# --------------------------------------------------------------------------- 3. broken bases

BROKEN_VEHICLES = [
    ('I_yy = "1 ft**-1000"', "mass.I_yy"),
    ('I_yy = "slug"', "mass.I_yy"),
    ("I_yy = 99999999999999999999999999999999999999999999", "mass.I_yy"),
    ('I_yy = "1e308 slug*ft^2"\nI_xx = "ft"', "mass.I_xx"),
    ("zz = " + "[" * 60 + "]" * 60, "mass.zz"),
]


@pytest.mark.parametrize("line,field", BROKEN_VEHICLES)
def test_a_broken_base_vehicle_is_a_field_path_error(line, field, tmp_path):
    """The sweep's own field (sweep.base, parameters[i].values[j]) and the vehicle file's
    field, in one message; exit 2, no internal error, nothing written."""
    from hoverlta.model.loader import bundled_text

    text = bundled_text("quadrotor")
    keys = {ln.split("=")[0].strip() for ln in line.splitlines()}
    lines = [ln for ln in text.splitlines() if ln.split("=")[0].strip() not in keys]
    at = lines.index("[mass]") + 1
    (tmp_path / "broken.toml").write_text("\n".join(lines[:at] + line.splitlines() + lines[at:]))
    par = '[[parameters]]\nname = "payload"\nvalues = ["0 lbf"]\n'
    r = _run(tmp_path, _sweep_text(par, base='base = "broken.toml"'))
    assert r.exit_code == 2, r.output
    assert "sweep.base: vehicle file 'broken.toml'" in r.output and f"{field}:" in r.output
    assert "internal error" not in r.output and "Traceback" not in r.output
    par = '[[parameters]]\nname = "vehicle"\nvalues = ["quadrotor", "broken.toml"]\n'
    r = _run(tmp_path, _sweep_text(par, base=""))
    assert r.exit_code == 2, r.output
    assert "parameters[0].values[1]: vehicle file 'broken.toml'" in r.output, r.output
    assert f"{field}:" in r.output and "internal error" not in r.output
    assert not (tmp_path / "r.parquet").exists() and not (tmp_path / "r.parquet.parts").exists()


# --------------------------------------------------------------------------- 4. sizes

HUGE = [
    ('samples = 90000000000', '[[parameters]]\nname = "Z_B"\ndistribution = "normal"\n'
     'mean = "20 ft"\nstd = "1 ft"\n'),
    ("", '[[parameters]]\nname = "payload"\nstart = "0 lbf"\nstop = "1e4 lbf"\n'
     "num = 1000000000\n"),
]  # fmt: skip


@pytest.mark.parametrize("sweep,par", HUGE, ids=["9e10-samples", "num-1e9"])
def test_a_huge_sweep_is_counted_estimated_and_refused_without_force(sweep, par, tmp_path):
    """Counted without making its variants, estimated from a measured pilot, refused with
    what it would take; nothing is left behind."""
    r = _run(tmp_path, _sweep_text(par, sweep))
    assert r.exit_code == 2, r.output
    assert "variants to compute" in r.output and "of computing" in r.output
    assert "--force" in r.output and "variants/s" in r.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.toml"]


def test_a_grid_of_a_trillion_values_takes_no_memory():
    """num = 10^12 (was a MemoryError at 10^9): the values are computed by index, exactly as
    the formula gives them one by one, and the sweep's metadata does not list them."""
    from hoverlta.sweeps.definition import Grid
    from hoverlta.sweeps.variants import variant_values

    par = '[[parameters]]\nname = "Z_B"\nstart = "6 m"\nstop = "14 m"\nnum = 1000000000000\n'
    spec = read_sweep_text(_sweep_text(par))
    grid = spec.parameters[0].values
    assert isinstance(grid, Grid) and spec.size == 10**12 and len(grid) == 10**12
    assert variant_values(spec, 10**12 - 1)["Z_B"] == 14.0
    assert variant_values(spec, 0)["Z_B"] == 6.0
    assert "values" not in spec.describe()["parameters"][0]
    for g in (Grid(6.0, 14.0, 9), Grid(0.0, 62.275, 7), Grid(1e-3, 7.0, 13, "log"),
              Grid(0.0, 10.0, 11, "linear", 0.7)):  # fmt: skip
        n = len(g)
        one_by_one = [
            g.start + g.step * i if g.step is not None
            else g.start * (g.stop / g.start) ** (i / (n - 1)) if g.spacing == "log"
            else g.start + (g.stop - g.start) * i / (n - 1)
            for i in range(n)
        ]  # fmt: skip
        rtol = 1e-14 if g.spacing == "log" else 0.0
        np.testing.assert_allclose(g.take(np.arange(n)), one_by_one, rtol=rtol, atol=0)
        assert list(g) == [g[i] for i in range(n)] and g[-1] == g[n - 1]


def test_chunk_size_has_the_same_cap_in_the_file_and_on_the_command_line(tmp_path):
    par = '[[parameters]]\nname = "payload"\nvalues = ["0 lbf"]\n'
    r = _run(tmp_path, _sweep_text(par), "--chunk-size", "99999999999999999999")
    assert r.exit_code == 2 and "--chunk-size: must be at most 262,144" in r.output, r.output
    r = _run(tmp_path, _sweep_text(par, "chunk_size = 262145"))
    assert r.exit_code == 2 and "sweep.chunk_size: must be at most 262,144" in r.output
    for bad in ("0", "-5"):
        r = _run(tmp_path, _sweep_text(par), "--chunk-size", bad)
        assert r.exit_code == 2 and "--chunk-size: must be at least 1" in r.output, r.output
    r = _run(tmp_path, _sweep_text(par), "--chunk-size", "262144")
    assert r.exit_code == 0, r.output
    from hoverlta.sweeps.runner import MAX_WORKERS

    for bad in ("0", str(MAX_WORKERS + 1), "99999999999999999999"):
        r = _run(tmp_path, _sweep_text(par), "--workers", bad, out="w.parquet")
        assert r.exit_code == 2 and f"--workers must be 1 to {MAX_WORKERS}" in r.output, r.output
    assert not (tmp_path / "w.parquet.parts").exists()


def test_force_runs_what_the_limits_refuse_and_progress_is_shown_in_a_log(tmp_path, monkeypatch):
    """With the limits made tiny: refused without --force (nothing written), run with it,
    the estimate printed first; a stderr that is not a terminal gets progress lines."""
    from hoverlta.cli import sweep as cli_sweep
    from hoverlta.sweeps import estimate, runner

    monkeypatch.setattr(runner, "ESTIMATE_FROM", 100)
    monkeypatch.setattr(estimate, "MAX_SECONDS", 1e-9)
    monkeypatch.setattr(cli_sweep._Ticker, "every", 0.0)
    par = '[[parameters]]\nname = "payload"\nstart = "0 lbf"\nstop = "8000 lbf"\nnum = 600\n'
    text = _sweep_text(par, "chunk_size = 100")
    r = _run(tmp_path, text)
    assert r.exit_code == 2 and "the limit is" in r.output and "--force" in r.output
    assert not (tmp_path / "r.parquet").exists() and not (tmp_path / "r.parquet.parts").exists()
    spec = tmp_path / "s.toml"
    out = tmp_path / "r.parquet"
    r = CliRunner().invoke(app, ["sweep", str(spec), "--out", str(out), "--force"])
    assert r.exit_code == 0, r.output
    assert "600 variants to compute: about" in r.stderr
    assert "of 600 variants (" in r.stderr and "variants/s, about" in r.stderr
    t = pq.read_table(out)
    assert t.num_rows == 600 and t.column("variant").to_pylist() == list(range(600))


def test_the_disk_estimate_is_near_the_file_written(tmp_path):
    """The estimated output (pilot rows compressed as the merge compresses them) against the
    file the run writes: within a factor of two."""
    from hoverlta.sweeps.estimate import estimate_sweep
    from hoverlta.sweeps.runner import run_sweep

    par = ('[[parameters]]\nname = "payload"\nstart = "0 lbf"\nstop = "8000 lbf"\nnum = 200\n'
           '[[parameters]]\nname = "rotor.z"\nstart = "6 ft"\nstop = "11 ft"\n'
           "num = 100\n")  # fmt: skip
    spec = read_sweep_text(_sweep_text(par, "chunk_size = 5000"))
    est = estimate_sweep(spec, spec.size, spec.n_chunks, 1, tmp_path)
    run_sweep(spec, tmp_path / "r.parquet")
    written = (tmp_path / "r.parquet").stat().st_size
    predicted = spec.size * est.output_bytes_per_variant + est.output_overhead
    assert 0.5 < predicted / written < 2.0, (predicted, written)
    assert est.disk_bytes > written and est.seconds > 0 and est.measured == 8192


def test_memory_does_not_grow_with_the_number_of_chunks(tmp_path):
    """Chunks are generated as they are needed and written as they finish: the peak of
    Python-tracked memory (numpy and Arrow buffers included) of a 20-chunk run is that
    of a 5-chunk run, not four times it."""
    import tracemalloc

    from hoverlta.sweeps.runner import run_sweep

    peaks = []
    for n in (5, 20):
        par = f'[[parameters]]\nname = "payload"\nstart = "0 lbf"\nstop = "8e3 lbf"\nnum = {n}\n'
        spec = read_sweep_text(_sweep_text(par + _Z_SAMPLES, "chunk_size = 400\nsamples = 400"))
        run_sweep(spec, tmp_path / f"warm{n}.parquet")
        tracemalloc.start()
        run_sweep(spec, tmp_path / f"r{n}.parquet")
        peaks.append(tracemalloc.get_traced_memory()[1])
        tracemalloc.stop()
        assert pq.read_metadata(tmp_path / f"r{n}.parquet").num_rows == n * 400
    assert peaks[1] < 1.5 * peaks[0], peaks


_Z_SAMPLES = (
    '[[parameters]]\nname = "Z_B"\ndistribution = "uniform"\nlow = "20 ft"\nhigh = "28 ft"\n'
)


# --------------------------------------------------------------------------- 5. leftovers

_SMALL = '[[parameters]]\nname = "payload"\nstart = "0 lbf"\nstop = "8000 lbf"\nnum = 60\n'


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_an_unreachable_scheduler_leaves_nothing(tmp_path, monkeypatch):
    from hoverlta.sweeps import runner

    monkeypatch.setattr(runner, "CONNECT_TIMEOUT", "1s")
    r = _run(tmp_path, _sweep_text(_SMALL), "--scheduler", f"tcp://127.0.0.1:{_free_port()}")
    assert r.exit_code == 2 and "--scheduler" in r.output and "cannot connect" in r.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.toml"]


def test_a_run_stopped_before_its_first_chunk_leaves_nothing(tmp_path):
    from hoverlta.sweeps.runner import run_sweep

    spec = read_sweep_text(_sweep_text(_SMALL, "chunk_size = 10"))

    def stop(*_):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_sweep(spec, tmp_path / "r.parquet", on_start=stop)
    assert list(tmp_path.iterdir()) == []


def test_stale_temporaries_of_killed_runs_are_removed_on_resume(tmp_path):
    """Ours (by their exact names) go on the next run of the same output; a user's files
    with similar names, in the directory and inside the parts directory, stay."""
    from hoverlta.sweeps.runner import run_sweep

    text = _sweep_text(_SMALL, "chunk_size = 10")
    spec = read_sweep_text(text)
    seen = []

    def stop_after_two(rows):
        seen.append(rows)
        if len(seen) == 2:
            raise KeyboardInterrupt

    for name in ("r.parquet", "r.csv"):
        out = tmp_path / name
        with pytest.raises(KeyboardInterrupt):
            run_sweep(spec, out, on_chunk=stop_after_two)
        seen.clear()
        parts = tmp_path / f"{name}.parts"
        ours = [parts / ".part-0000004.tmp-4242-140001", tmp_path / f".{name}.tmp-4242",
                tmp_path / f".{name}.units.json.ab12_x9z.tmp",
                parts / ".manifest.json.q1w2e3r4.tmp"]  # fmt: skip
        theirs = [parts / "notes.txt", tmp_path / f".{name}.tmp-mine", tmp_path / f"{name}.tmp-1"]
        for f in ours + theirs:
            f.write_text("x")
        r = _run(tmp_path, text, out=name)
        assert r.exit_code == 0 and "resuming: 20 of 60" in r.output, r.output
        assert not any(f.exists() for f in ours)
        assert all(f.exists() for f in theirs)
        assert sorted(p.name for p in parts.iterdir()) == ["notes.txt"]  # ours gone, not theirs
        (parts / "notes.txt").unlink()
        parts.rmdir()
    a = pq.read_table(tmp_path / "r.parquet")
    b = pacsv.read_csv(tmp_path / "r.csv")
    assert a.num_rows == b.num_rows == 60
    np.testing.assert_array_equal(a.column("pitch_period"), b.column("pitch_period"))


def test_parts_left_by_a_run_killed_after_its_final_rename_are_removed(tmp_path, monkeypatch):
    from hoverlta.sweeps.runner import run_sweep
    from hoverlta.sweeps.store import PartStore

    text = _sweep_text(_SMALL, "chunk_size = 10")
    spec = read_sweep_text(text)

    def killed(self):
        raise KeyboardInterrupt

    with monkeypatch.context() as m:
        m.setattr(PartStore, "_remove_ours", killed)
        with pytest.raises(KeyboardInterrupt):
            run_sweep(spec, tmp_path / "r.parquet")
    assert (tmp_path / "r.parquet").exists() and (tmp_path / "r.parquet.parts").is_dir()
    r = _run(tmp_path, text)
    assert r.exit_code == 2 and "exists (use --overwrite)" in r.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.parquet", "s.toml"]
    assert pq.read_table(tmp_path / "r.parquet").num_rows == 60


def test_a_second_run_on_the_same_output_is_refused(tmp_path):
    from hoverlta.sweeps.store import PartStore

    text = _sweep_text(_SMALL, "chunk_size = 10")
    spec = read_sweep_text(text)
    first = PartStore(tmp_path / "r.parquet", spec)
    first.open()
    try:
        r = _run(tmp_path, text)
        assert r.exit_code == 2 and "another hoverlta sweep is writing" in r.output, r.output
        assert (tmp_path / "r.parquet.parts" / "manifest.json").exists()
    finally:
        first.close()
    assert not (tmp_path / "r.parquet.parts").exists()
    assert _run(tmp_path, text).exit_code == 0


# --------------------------------------------------------------------------- 6. sweep-plot


@pytest.fixture(scope="module")
def z_grid(tmp_path_factory):
    """Z_B on a 6-14 m grid (9 values) at two payloads."""
    d = tmp_path_factory.mktemp("zgrid")
    par = ('[[parameters]]\nname = "Z_B"\nstart = "6 m"\nstop = "14 m"\nnum = 9\n'
           '[[parameters]]\nname = "payload"\nvalues = ["0 lbf", "5000 lbf"]\n')  # fmt: skip
    r = _run(d, _sweep_text(par))
    assert r.exit_code == 0, r.output
    return d / "r.parquet"


@pytest.mark.parametrize(
    "where,words",
    [
        ("Z_B==10 ft", "below every value (Z_B takes 9 values from 19.69 ft to 45.93 ft)"),
        ("Z_B==50 ft", "above every value"),
        ("Z_B==7.5 m", "the nearest values are 22.97 ft and 26.25 ft"),
        ("Z_B==6.5", "the nearest values are 19.69 ft and 22.97 ft"),
    ],
)
def test_where_refuses_a_value_that_is_not_on_the_grid(z_grid, where, words, tmp_path):
    out = tmp_path / "p.png"
    r = CliRunner().invoke(app, ["sweep-plot", str(z_grid), "--x", "payload", "--where", where,
                                 "--out", str(out)])  # fmt: skip
    assert r.exit_code == 2, r.output
    assert f"--where: {where}: no variant has Z_B" in r.output and words in r.output, r.output
    assert not out.exists()


def test_where_says_which_value_it_used_and_wrote_is_printed_either_way(z_grid, tmp_path):
    """Within a tenth of the grid spacing the nearest value is used, said on stderr and in the
    title; exact values silently. ``wrote PATH`` on stdout with --out and without."""
    from hoverlta.plotting.sweep.figure import sweep_figure

    out = tmp_path / "p.png"
    args = ["sweep-plot", str(z_grid), "--x", "payload", "--where", "Z_B==23 ft"]
    r = CliRunner().invoke(app, [*args, "--out", str(out)])
    assert r.exit_code == 0, r.output
    assert "note: --where Z_B==23 ft: no variant has exactly that; using the nearest value, " \
           "Z_B = 22.97 ft" in r.stderr  # fmt: skip
    assert r.stdout == f"wrote {out}\n" and out.exists()
    fig = sweep_figure(z_grid, x="payload", where=["Z_B==7 m"])
    assert "(Z_B = 22.97 ft)" in fig._suptitle.get_text()
    r = CliRunner().invoke(app, ["sweep-plot", str(z_grid), "--x", "payload", "--where",
                                 "Z_B==7 m"])  # fmt: skip
    default = z_grid.with_name("r-modes-payload.png")
    assert r.exit_code == 0 and r.stdout == f"wrote {default}\n" and default.exists(), r.output
    assert "note" not in r.stderr


def test_an_existing_output_is_refused_without_a_blank_line_first(tmp_path):
    _run(tmp_path, _sweep_text(_SMALL))
    r = _run(tmp_path, _sweep_text(_SMALL))
    assert r.exit_code == 2 and r.output.startswith("error: --out:"), repr(r.output)


# --------------------------------------------------------------------------- 7. limits

BAD_LIMITS = [
    ("pitch_damping_ratio>=0.05>=1", "one comparison per requirement"),
    ("pitch_damping_ratio>=0.05<=1", "one comparison per requirement"),
    ("pitch_damping_ratio>=nan", "must be a finite number"),
    ("pitch_damping_ratio<=inf", "must be a finite number"),
    ("pitch_damping_ratio>=-inf", "must be a finite number"),
    ("pitch_damping_ratio<=1e400", "must be a finite number"),
]


@pytest.mark.parametrize("limit,words", BAD_LIMITS)
def test_a_limit_that_cannot_mean_what_it_says_is_refused(limit, words, z_grid):
    """Was read as '>=0.05' (the rest dropped) or accepted as a limit nothing meets; refused by
    sweep-plot (--limit and --where) and by check alike."""
    for args in (
        ["sweep-plot", str(z_grid), "--x", "payload", "--kind", "feasible", "--limit", limit],
        ["sweep-plot", str(z_grid), "--x", "payload", "--where", limit],
        ["check", "quadrotor", "--limit", limit],
    ):
        r = CliRunner().invoke(app, args)
        assert r.exit_code == 2, (args, r.output)
        option = "--where" if "--where" in args else "--limit"
        assert r.output.startswith(f"error: {option}: ") and words in r.output, r.output


def test_a_range_as_two_limits_is_read_as_two(z_grid):
    from hoverlta.sweeps.results import SweepResults

    d = SweepResults(z_grid)
    lo = d.limit("pitch_damping_ratio>=0.05", "--limit")
    hi = d.limit("pitch_damping_ratio<=1", "--limit")
    assert (lo.op, lo.value, hi.op, hi.value) == (">=", 0.05, "<=", 1.0)
