#!/usr/bin/env bash
# Benchmarks beside MuJoCo: for each group of hydroarm's criterion benchmarks, runs the
# MuJoCo comparison model (benches/mujoco), the group (`cargo bench`), and the MuJoCo model
# again, back to back, then prints every median and its ratio to MuJoCo's time per 1 ms step
# measured around it (mean of the two runs). Absolute times drift with the machine's load;
# the ratios are what the README reports.
# The group "harness" (the hydroarm binary on the packaged FMUs) also times the same closed
# loop driven by fmpy's FMU2Slave (tests/python/bench_fmpy_loop.py, five runs each: the
# couplings only, and the harness's whole work per step) right after it and prints the
# ratios of the medians.
# Every group but "harness" (which runs on two threads) and its MuJoCo runs are pinned to one
# processor, BENCH_CPU (default 0), when `taskset` exists: on the shared 2-core virtual machine
# the two processors run at different and changing speeds, and a benchmark that migrates
# between them mixes the two in its samples.
# Usage: scripts/bench.sh [group...]   groups: dual-arm controller coupled plant control ode
#                                      passive hydro harness (default: all)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
py="$(scripts/venv.sh)"
req="benches/mujoco/requirements.txt"
stamp="target/venv/.requirements-bench"
if ! cmp -s "$req" "$stamp"; then
    "$py" -m pip install --quiet --disable-pip-version-check -r "$req" >&2
    cp "$req" "$stamp"
fi
declare -A target=(
    [dual-arm]="-p dual-arm-dynamics-fmu --bench do_step"
    [controller]="-p hybrid-impedance-controller-fmu --bench do_step"
    [coupled]="-p hybrid-impedance-controller-fmu --bench coupled"
    [plant]="-p hydroarm-plant --bench step"
    [control]="-p hydroarm-control --bench sample"
    [ode]="-p hydroarm-ode --bench dopri5"
    [passive]="-p passive-foundation-fmu --bench do_step"
    [hydro]="-p link-hydrodynamics-fmu --bench do_step"
    [harness]="-p hydroarm --bench coupled"
)
groups=("$@")
[ ${#groups[@]} -eq 0 ] && groups=(dual-arm controller coupled plant control ode passive hydro harness)
cargo bench --workspace --no-run >&2
if [[ " ${groups[*]} " == *" harness "* ]]; then
    cargo xtask package >&2
    cargo build --release -p hydroarm >&2
fi
out="target/bench"
mkdir -p "$out"
cpu="${BENCH_CPU:-0}"
pin=()
command -v taskset >/dev/null && pin=(taskset -c "$cpu")
: > "$out/runs.tsv"
for g in "${groups[@]}"; do
    [ -n "${target[$g]:-}" ] || { echo "unknown group $g" >&2; exit 2; }
    on=("${pin[@]}")
    [ "$g" = harness ] && on=()
    before="$("${on[@]}" "$py" benches/mujoco/mujoco_dualarm.py)"
    started="$(date +%s.%N)"
    # shellcheck disable=SC2086
    "${on[@]}" cargo bench ${target[$g]} >&2
    if [ "$g" = harness ]; then
        target/release/hydroarm run -p hybrid --starts-json "$out/starts.json" --csv "$out/run.csv" >/dev/null
        for _ in 1 2 3 4 5; do
            "$py" tests/python/bench_fmpy_loop.py "$out/starts.json"
            "$py" tests/python/bench_fmpy_loop.py "$out/starts.json" --like "$out/run.csv"
        done > "$out/fmpy.txt"
    fi
    after="$("${on[@]}" "$py" benches/mujoco/mujoco_dualarm.py)"
    printf '%s\t%s\t%s\t%s\n' "$g" "$started" "$before" "$after" >> "$out/runs.tsv"
done
"$py" - "$out/runs.tsv" <<'PY'
import json, pathlib, re, sys
us = lambda s: float(re.search(r": ([0-9.]+) us per 1 ms step", s).group(1))
runs = [line.split("\t") for line in pathlib.Path(sys.argv[1]).read_text().splitlines()]
estimates = sorted(pathlib.Path("target/criterion").glob("**/new/estimates.json"))
version = re.search(r"mujoco ([^:]+):", runs[0][2]).group(1)
print(f"MuJoCo {version}, comparable model (benches/mujoco), RK4 at 1 ms, measured before and after each group\n")
print("| benchmark | median | MuJoCo step around it | ratio |")
print("| --- | --- | --- | --- |")
for i, (group, started, before, after) in enumerate(runs):
    if group == "harness":
        continue  # whole runs, compared with fmpy below
    end = float(runs[i + 1][1]) if i + 1 < len(runs) else float("inf")
    ref = 0.5 * (us(before) + us(after))
    for est in estimates:
        if not (float(started) <= est.stat().st_mtime < end):
            continue
        title = json.loads((est.parent / "benchmark.json").read_text())["title"]
        median = json.loads(est.read_text())["median"]["point_estimate"] / 1e3
        print(f"| {title} | {median:.2f} us | {ref:.2f} us ({us(before):.1f} / {us(after):.1f}) | {median / ref:.3f} |")
fmpy = pathlib.Path("target/bench/fmpy.txt")
harness = [e for e in estimates if json.loads((e.parent / "benchmark.json").read_text())["title"] == "harness/run/hybrid_5s"]
if any(g == "harness" for g, *_ in runs) and fmpy.exists() and harness:
    hm = json.loads(harness[0].read_text())["median"]["point_estimate"] / 1e6
    print(f"\nthe same 5 s closed loop (5000 coupled steps); harness run/hybrid_5s (60 signals recorded, both FMU states saved every step): {hm:.1f} ms")
    for label, key in (("couplings only", "couplings only"), ("the harness's work per step", "like the harness")):
        walls = sorted(float(re.search(r"steps in ([0-9.]+) s", line).group(1)) for line in fmpy.read_text().splitlines() if key in line)
        fm = walls[len(walls) // 2] * 1e3
        print(f"fmpy FMU2Slave, {label}: median of {len(walls)} runs {fm:.1f} ms; the harness is {fm / hm:.2f}x faster")
PY
