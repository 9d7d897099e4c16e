#!/usr/bin/env bash
# The sweep's benchmarks: runs per second per core and the speed-up from 1 to 2 threads
# (criterion, `cargo bench -p hydroarm --bench sweep`: 4 draws of the Table 2 sweep, 16
# coupled 5 s runs), then the Dask cluster's overhead per run against the local runner:
# the same DRAWS-draw sweep (default 20, i.e. 80 runs) by `hydroarm sweep --threads 2` and
# by scripts/sweep_dask.py on a LocalCluster of 2 one-thread workers (4 shards).
#
#   scripts/sweep_bench.sh [DRAWS]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
draws="${1:-20}"
cargo xtask package
cargo build --release --quiet -p hydroarm
cargo bench -p hydroarm --bench sweep
python="$(scripts/venv.sh)"
out=target/hydroarm/sweep/bench
rm -rf "$out"
mkdir -p "$out"
t0=$(date +%s.%N)
target/release/hydroarm sweep -s table2 --draws "$draws" --threads 2 --no-plots --out "$out/local.json" > "$out/local.txt"
t1=$(date +%s.%N)
"$python" scripts/sweep_dask.py --local-workers 2 --shards 4 -s table2 --draws "$draws" --work "$out/shards" --out "$out/dask.json" > "$out/dask.txt"
t2=$(date +%s.%N)
cmp "$out/local.json" "$out/dask.json"
runs=$(python3 -c "import json; d=json.load(open('$out/local.json')); print(d['summary']['draws'] * len({p for c in d['header']['comparisons'] for p in (c['conventional'], c['hybrid'])}))")
tail -1 "$out/dask.txt"
python3 - "$t0" "$t1" "$t2" "$runs" <<'PY'
import sys
t0, t1, t2, runs = map(float, sys.argv[1:])
local, dask = t1 - t0, t2 - t1
print(f"local: {local:.2f} s for {runs:.0f} runs ({local / runs * 1e3:.1f} ms per run on 2 threads); "
      f"dask (cluster start, broadcast, merge included): {dask:.2f} s; overhead {(dask - local) / runs * 1e3:.1f} ms per run; "
      "the results are identical (cmp)")
PY
