#!/usr/bin/env bash
# Peak memory and MCAP size of `hydroarm run` against the simulated time: the table2 scenario
# with stop = 5 s, 60 s and 3600 s (one simulated hour at the 1 ms step), preset hybrid_itae,
# the MCAP log streamed with --mcap. Prints one line per run: simulated seconds, peak resident
# set (the kernel's VmHWM, from /usr/bin/time -v), MCAP bytes, wall seconds.
#
#   scripts/long_run_memory.sh [STOPS...]      (default: 5 60 3600; the hour takes ~15 min)
#
# Uses target/release/hydroarm (built here if missing; HYDROARM_BIN overrides it, copied to
# a temporary directory so that a rebuild during the run cannot touch it) and the FMUs of
# target/fmu (or $HYDROARM_FMU_DIR). The MCAP files are deleted after measuring.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
stops=("$@")
[ ${#stops[@]} -eq 0 ] && stops=(5 60 3600)
bin="${HYDROARM_BIN:-target/release/hydroarm}"
[ -x "$bin" ] || cargo build --release -p hydroarm
[ -x /usr/bin/time ] || { echo "needs /usr/bin/time (GNU time)" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$bin" "$work/hydroarm"
echo "date: $(date -u +%Y-%m-%dT%H:%MZ), $(git rev-parse --short HEAD 2>/dev/null || echo '?'), preset hybrid_itae, step 1 ms"
printf '%-14s %-18s %-16s %s\n' "simulated_s" "peak_rss_KiB" "mcap_bytes" "wall_s"
for stop in "${stops[@]}"; do
    sed -e "s/^stop = .*/stop = ${stop}.0/" scenarios/table2.toml > "$work/long_${stop}.toml"
    grep -q "^stop = ${stop}.0" "$work/long_${stop}.toml"
    /usr/bin/time -v "$work/hydroarm" run -s "$work/long_${stop}.toml" -p hybrid_itae --mcap "$work/run.mcap" \
        > "$work/out.txt" 2> "$work/time.txt" || { cat "$work/out.txt" "$work/time.txt" >&2; exit 1; }
    rss=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$work/time.txt")
    wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$work/time.txt")
    size=$(stat -c %s "$work/run.mcap")
    printf '%-14s %-18s %-16s %s\n' "$stop" "$rss" "$size" "$wall"
    rm -f "$work/run.mcap"
done
