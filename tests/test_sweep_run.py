"""Running sweeps: Parquet/CSV output with units, atomic parts, resume, Dask, the CLI."""

import json

import numpy as np
import pyarrow as pa
import pyarrow.csv as pacsv
import pyarrow.parquet as pq
import pytest
from typer.testing import CliRunner

from hoverlta.cli.main import app
from hoverlta.model.errors import InputError
from hoverlta.sweeps.parse import load_sweep
from hoverlta.sweeps.runner import run_sweep

SPEC = """
[sweep]
name = "run test"
base = "trirotor"
seed = 9
samples = 5
chunk_size = 16

[[parameters]]
name = "payload"
start = "0 lbf"
stop = "12000 lbf"
num = 5

[[parameters]]
name = "rotor.z"
distribution = "uniform"
low = "5 ft"
high = "12 ft"
"""


@pytest.fixture
def spec_file(tmp_path):
    f = tmp_path / "sweep.toml"
    f.write_text(SPEC)
    return f


def test_cli_sweep_parquet_with_units_and_metadata(spec_file, tmp_path):
    out = tmp_path / "r.parquet"
    r = CliRunner().invoke(app, ["sweep", str(spec_file), "--out", str(out), "--json"])
    assert r.exit_code == 0, r.output
    summary = json.loads(r.stdout[r.stdout.index("{") :])
    assert summary["variants"] == 25 and summary["computed"] == 25
    t = pq.read_table(out)
    assert t.num_rows == 25
    assert t.column("variant").to_pylist() == list(range(25))
    names = t.column_names
    for col in ("payload", "rotor.z", "feasible", "reason", "pitch_damping_ratio", "pitch_period",
                "roll_damping_ratio", "heave_time_constant", "yaw_time_constant", "M_q", "L_p",
                "collective_w_dot", "differential_cyclic_r_dot", "rotor3_collective",
                "max_thrust_trimmed", "thrust_margin", "lon_modes"):  # fmt: skip
        assert col in names, col
    field = t.schema.field("payload")
    assert field.metadata[b"unit"] == b"kg"
    assert t.schema.field("pitch_period").metadata[b"unit"] == b"s"
    meta = json.loads(t.schema.metadata[b"hoverlta.sweep"])
    assert meta["name"] == "run test" and meta["variants"] == 25
    assert t.schema.field("pitch_damping_ratio").nullable
    assert not list(tmp_path.glob(".*tmp*")) and not (tmp_path / "r.parquet.parts").exists()
    # already there: refused, unless --overwrite
    r = CliRunner().invoke(app, ["sweep", str(spec_file), "--out", str(out)])
    assert r.exit_code == 2 and "--overwrite" in r.output
    r = CliRunner().invoke(app, ["sweep", str(spec_file), "--out", str(out), "--overwrite"])
    assert r.exit_code == 0 and pq.read_table(out).equals(t)


def test_csv_output_equals_parquet(spec_file, tmp_path):
    spec = load_sweep(spec_file)
    run_sweep(spec, tmp_path / "r.parquet")
    run_sweep(spec, tmp_path / "r.csv")
    a = pq.read_table(tmp_path / "r.parquet")
    b = pacsv.read_csv(tmp_path / "r.csv")
    assert b.num_rows == a.num_rows
    for col in ("payload", "pitch_damping_ratio", "rotor1_thrust"):
        x = a.column(col).to_numpy(zero_copy_only=False)
        y = b.column(col).cast(pa.float64()).to_numpy(zero_copy_only=False)
        np.testing.assert_allclose(y, x, rtol=1e-15)


def test_interrupted_run_resumes_without_losing_chunks(spec_file, tmp_path):
    spec = load_sweep(spec_file)
    assert spec.n_chunks == 2
    ref = tmp_path / "ref.parquet"
    run_sweep(spec, ref)
    from dataclasses import replace

    small = replace(spec, chunk_size=4)  # 7 chunks
    out = tmp_path / "r.parquet"
    seen = []

    def stop_after_three(rows):
        seen.append(rows)
        if len(seen) == 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_sweep(small, out, on_chunk=stop_after_three)
    parts = sorted(p.name for p in (tmp_path / "r.parquet.parts").glob("part-*.parquet"))
    assert len(parts) >= 3 and not out.exists()
    started = []
    run = run_sweep(small, out, on_start=lambda total, done: started.append(done))
    assert started[0] >= 12 and run.computed == 25 - started[0]
    assert pq.read_table(out).equals(pq.read_table(ref))
    # a different definition with the old parts in the way is refused, --restart discards
    seen.clear()
    with pytest.raises(KeyboardInterrupt):
        run_sweep(small, tmp_path / "s.parquet", on_chunk=stop_after_three)
    with pytest.raises(InputError, match="--restart"):
        run_sweep(spec, tmp_path / "s.parquet")
    run_sweep(spec, tmp_path / "s.parquet", restart=True)
    assert pq.read_table(tmp_path / "s.parquet").equals(pq.read_table(ref))


def test_dask_local_cluster_gives_the_same_results(spec_file, tmp_path):
    distributed = pytest.importorskip("distributed")
    spec = load_sweep(spec_file)
    from dataclasses import replace

    spec = replace(spec, chunk_size=9)  # 3 chunks
    run_sweep(spec, tmp_path / "local.parquet")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:  # fmt: skip
        run_sweep(spec, tmp_path / "dask.parquet", client=client)
        run_sweep(spec, tmp_path / "dask-shared.parquet", client=client, shared_filesystem=True)
    ref = pq.read_table(tmp_path / "local.parquet")
    assert pq.read_table(tmp_path / "dask.parquet").equals(ref)
    assert pq.read_table(tmp_path / "dask-shared.parquet").equals(ref)


def test_bad_options_exit_2(spec_file, tmp_path):
    out = str(tmp_path / "r.parquet")
    r = CliRunner().invoke(app, ["sweep", str(spec_file), "--out", out, "--workers", "0"])
    assert r.exit_code == 2 and "--workers" in r.output
    r = CliRunner().invoke(app, ["sweep", str(spec_file), "--out", out, "--chunk-size", "0"])
    assert r.exit_code == 2 and "--chunk-size" in r.output
    r = CliRunner().invoke(app, ["sweep", str(spec_file), "--out", out, "--scheduler",
                                 "tcp://127.0.0.1:1", "--workers", "2"])  # fmt: skip
    assert r.exit_code == 2 and "at most one" in r.output
    r = CliRunner().invoke(app, ["sweep", str(spec_file), "--out", str(tmp_path / "no/r.parquet")])
    assert r.exit_code == 2 and "no such directory" in r.output


def test_cli_variant_prints_analyze_of_that_variant(spec_file, tmp_path):
    out = tmp_path / "r.parquet"
    run_sweep(load_sweep(spec_file), out)
    row = pq.read_table(out).slice(13, 1).to_pylist()[0]
    r = CliRunner().invoke(app, ["sweep", str(spec_file), "--variant", "13"])
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert d["parameters"]["rotor.z"] == pytest.approx(row["rotor.z"], rel=1e-15)
    pitch = [m for m in d["analysis"]["modes"] if m["name"] == "pitch oscillation"][0]
    assert pitch["damping_ratio"] == pytest.approx(row["pitch_damping_ratio"], rel=1e-9)
    assert d["analysis"]["derivatives"]["M_q"] == pytest.approx(row["M_q"], rel=1e-9)
    r = CliRunner().invoke(app, ["sweep", str(spec_file), "--variant", "25"])
    assert r.exit_code == 2 and "--variant" in r.output
