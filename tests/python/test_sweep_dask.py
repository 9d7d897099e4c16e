"""`hydroarm sweep` on a cluster: on Dask (scripts/sweep_dask.py, a LocalCluster of two worker
processes on this machine) the shards run as Dask tasks from the binary and FMUs the driver
broadcasts, and the merged result is byte for byte the local rayon run's; the same for the
Slurm array script (scripts/sweep_slurm.sh) run as two array tasks."""
import json
import pathlib
import subprocess
import sys

import pytest

from conftest import FMU_DIR, ROOT

HYDROARM = ROOT / "target" / "release" / "hydroarm"
SMALL = ROOT / "crates" / "harness" / "tests" / "sweep_small.toml"
sys.path.insert(0, str(ROOT / "scripts"))


@pytest.fixture(scope="module")
def binary():
    if not HYDROARM.is_file():
        pytest.fail(f"{HYDROARM} is missing: cargo build --release -p hydroarm (scripts/test.sh does)", pytrace=False)
    return HYDROARM


def test_dask_local_cluster_equals_the_local_run(binary, tmp_path):
    local = tmp_path / "local.json"
    r = subprocess.run([str(binary), "sweep", "-s", str(SMALL), "--draws", "8", "--threads", "2", "--no-plots",
                        "--out", str(local), "--fmu-dir", str(FMU_DIR)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    import sweep_dask
    merged = tmp_path / "dask.json"
    code = sweep_dask.main(["--local-workers", "2", "--shards", "3", "-s", str(SMALL), "--draws", "8",
                            "--hydroarm", str(binary), "--fmu-dir", str(FMU_DIR), "--work", str(tmp_path / "shards"),
                            "--out", str(merged), "--plots", str(tmp_path / "plots")])
    assert code == 0
    shards = sorted((tmp_path / "shards").glob("shard-*-of-3.json"))
    assert [json.loads(s.read_text())["shard"] for s in shards] == [[0, 3], [1, 3], [2, 3]]
    a, b = local.read_bytes(), merged.read_bytes()
    doc = json.loads(a)
    print(f"{doc['summary']['ok']} ok draws; local {len(a)} bytes, dask {len(b)} bytes")
    assert doc["summary"]["ok"] == 8
    assert a == b
    assert (tmp_path / "plots" / "win_fraction.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_failing_shard_is_reported_by_the_driver(binary, tmp_path):
    """A shard whose command fails (here an unknown scenario) surfaces as the task's error
    with hydroarm's message, instead of a partial merge."""
    import sweep_dask
    with pytest.raises(RuntimeError, match="exit 2"):
        sweep_dask.main(["--local-workers", "1", "--shards", "1", "-s", str(tmp_path / "missing.toml"),
                         "--hydroarm", str(binary), "--fmu-dir", str(FMU_DIR), "--work", str(tmp_path / "w"),
                         "--out", str(tmp_path / "o.json")])


def test_slurm_array_script_shards_merge_to_the_local_run(binary, tmp_path):
    """scripts/sweep_slurm.sh as two array tasks (SLURM_ARRAY_TASK_ID 0 and 1, run here one
    after the other in a copy of the layout it expects), merged: the local run's bytes."""
    local = tmp_path / "local.json"
    base = [str(binary), "sweep", "-s", str(SMALL), "--draws", "4", "--no-plots", "--fmu-dir", str(FMU_DIR)]
    assert subprocess.run(base + ["--out", str(local)], capture_output=True).returncode == 0
    env = {"PATH": "/usr/bin:/bin", "HYDROARM": str(binary), "HYDROARM_FMU_DIR": str(FMU_DIR), "SLURM_SUBMIT_DIR": str(tmp_path)}
    for j in (0, 1):
        r = subprocess.run(["bash", str(ROOT / "scripts" / "sweep_slurm.sh"), str(SMALL), "2", "--draws", "4"],
                           env={**env, "SLURM_ARRAY_TASK_ID": str(j)}, capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
    shards = sorted((tmp_path / "target" / "hydroarm" / "sweep" / "slurm").glob("sweep_small.shard-*-of-2.json"))
    assert len(shards) == 2
    merged = tmp_path / "merged.json"
    r = subprocess.run([str(binary), "sweep-merge", "--out", str(merged)] + [str(s) for s in shards], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert merged.read_bytes() == local.read_bytes()
    r = subprocess.run(["bash", str(ROOT / "scripts" / "sweep_slurm.sh"), str(SMALL), "2"], env=env, capture_output=True, text=True)
    assert r.returncode != 0 and "not a Slurm array task" in r.stderr
