#!/usr/bin/env python3
"""Runs a `hydroarm sweep` on a Dask cluster: one task per seeded shard, then `hydroarm
sweep-merge` here. The merged result is the same file, byte for byte, as an unsharded
local `hydroarm sweep` of the same scenario and seed (the draws depend only on (seed, i)).

Dask does all the scheduling. The workers need no shared file system and nothing
installed but Python and dask: the driver broadcasts the `hydroarm` binary, the FMUs and
the scenario file to them (one copy per worker, cached under its temporary directory by
content hash), and each task runs `hydroarm sweep --shard j/k` there and returns the shard
file's text. The binary must run on the workers (same architecture, a glibc at least as
new as the one it was built against).

  python="$(scripts/venv.sh)"
  "$python" scripts/sweep_dask.py --local-workers 2 --shards 4 -s table2 --draws 40
  "$python" scripts/sweep_dask.py --scheduler tcp://head-node:8786 --shards 64 -s table2

Options: --scenario/-s (built-in name or TOML file), --draws, --seed, --shards (default:
2 per worker thread), --threads (per task, default 1: Dask's worker threads are the
parallelism), --hydroarm (default target/release/hydroarm), --fmu-dir (default
target/fmu), --work (shard files, default target/hydroarm/sweep/dask), --out (merged
result), --plots (figures of the merged result).
"""
import argparse
import hashlib
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]


def materialize(bundle):
    """Writes the bundle's files under the worker's temporary directory (once per content)."""
    base = pathlib.Path(tempfile.gettempdir()) / f"hydroarm-dask-{bundle['digest'][:16]}"
    done = base / ".complete"
    if not done.exists():
        staging = pathlib.Path(tempfile.mkdtemp(prefix="hydroarm-dask-staging-"))
        (staging / "fmu").mkdir()
        for name, data in bundle["files"].items():
            path = staging / name
            path.write_bytes(data)
        (staging / "hydroarm").chmod(0o755)
        (staging / ".complete").write_text("ok\n")
        try:
            staging.rename(base)
        except OSError:
            if not done.exists():
                # An incomplete copy left by a worker that died while writing it.
                shutil.rmtree(base, ignore_errors=True)
                staging.rename(base)
            else:
                # Another task of this worker got there first; its copy has the same content.
                shutil.rmtree(staging, ignore_errors=True)
    return base


def run_shard(bundle, j, k, threads, draws, seed):
    """One Dask task: `hydroarm sweep --shard j/k` on this worker; returns the shard file's text."""
    base = materialize(bundle)
    scenario = str(base / "scenario.toml") if "scenario.toml" in bundle["files"] else bundle["scenario"]
    work = pathlib.Path(tempfile.mkdtemp(prefix=f"hydroarm-shard-{j}-of-{k}-"))
    out = work / "shard.json"
    cmd = [str(base / "hydroarm"), "sweep", "-s", scenario, "--fmu-dir", str(base / "fmu"),
           "--shard", f"{j}/{k}", "--threads", str(threads), "--out", str(out)]
    if draws is not None:
        cmd += ["--draws", str(draws)]
    if seed is not None:
        cmd += ["--seed", str(seed)]
    t0 = time.perf_counter()
    r = subprocess.run(cmd, cwd=work, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"shard {j}/{k} on {os.uname().nodename}: exit {r.returncode}\n{r.stderr}")
    text = out.read_text()
    shutil.rmtree(work, ignore_errors=True)
    return {"shard": j, "text": text, "seconds": time.perf_counter() - t0, "host": os.uname().nodename}


def bundle_of(args):
    files = {"hydroarm": pathlib.Path(args.hydroarm).read_bytes()}
    for fmu in sorted(pathlib.Path(args.fmu_dir).glob("*.fmu")):
        files[f"fmu/{fmu.name}"] = fmu.read_bytes()
    scenario = args.scenario
    if pathlib.Path(scenario).is_file():
        files["scenario.toml"] = pathlib.Path(scenario).read_bytes()
    h = hashlib.sha256()
    for name in sorted(files):
        h.update(name.encode() + b"\0" + hashlib.sha256(files[name]).digest())
    return {"files": files, "scenario": scenario, "digest": h.hexdigest()}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    where = p.add_mutually_exclusive_group(required=True)
    where.add_argument("--scheduler", help="address of a running Dask scheduler, e.g. tcp://head-node:8786")
    where.add_argument("--local-workers", type=int, help="start a LocalCluster of this many one-thread worker processes")
    p.add_argument("-s", "--scenario", default="table2")
    p.add_argument("--draws", type=int)
    p.add_argument("--seed", type=int)
    p.add_argument("--shards", type=int)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--hydroarm", default=str(ROOT / "target" / "release" / "hydroarm"))
    p.add_argument("--fmu-dir", default=os.environ.get("HYDROARM_FMU_DIR", str(ROOT / "target" / "fmu")))
    p.add_argument("--work", default=str(ROOT / "target" / "hydroarm" / "sweep" / "dask"))
    p.add_argument("--out", default=str(ROOT / "target" / "hydroarm" / "sweep" / "dask.json"))
    p.add_argument("--plots")
    args = p.parse_args(argv)

    from dask.distributed import Client, LocalCluster

    t0 = time.perf_counter()
    cluster = LocalCluster(n_workers=args.local_workers, threads_per_worker=1, processes=True) if args.local_workers else None
    client = Client(cluster if cluster else args.scheduler)
    try:
        cores = sum(w["nthreads"] for w in client.scheduler_info()["workers"].values())
        k = args.shards or 2 * cores
        t1 = time.perf_counter()
        files = bundle_of(args)
        bundle = client.scatter(files, broadcast=True)
        run = f"hydroarm-{files['digest'][:12]}-{os.getpid()}-{time.time_ns()}"
        futures = [client.submit(run_shard, bundle, j, k, args.threads, args.draws, args.seed, key=f"{run}-shard-{j}-of-{k}", pure=False)
                   for j in range(k)]
        work = pathlib.Path(args.work)
        work.mkdir(parents=True, exist_ok=True)
        for old in work.glob("shard-*-of-*.json"):
            old.unlink()
        shards = []
        task_seconds = 0.0
        for f in futures:
            r = f.result()
            path = work / f"shard-{r['shard']}-of-{k}.json"
            path.write_text(r["text"])
            shards.append(path)
            task_seconds += r["seconds"]
        t2 = time.perf_counter()
    finally:
        client.close()
        if cluster:
            cluster.close()
    cmd = [args.hydroarm, "sweep-merge", "--out", args.out] + (["--plots", args.plots] if args.plots else []) + [str(s) for s in shards]
    r = subprocess.run(cmd, capture_output=True, text=True)
    sys.stdout.write(r.stdout)
    sys.stderr.write(r.stderr)
    if r.returncode != 0:
        return r.returncode
    print(f"dask: {k} shards on {cores} worker threads; cluster start {t1 - t0:.2f} s, "
          f"shards {t2 - t1:.2f} s wall ({task_seconds:.2f} s inside the tasks)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
