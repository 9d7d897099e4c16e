#!/usr/bin/env bash
# Instruction counts (valgrind callgrind, inclusive Ir) of N closed-loop 1 ms steps of the
# table2 plant (fmi2DoStep of DualArmDynamics, called from hydroarm_steps::plant_step) and the
# hybrid impedance controller (HybridImpedanceController, hydroarm_steps::controller_step),
# through the packaged FMUs (target/fmu, or
# HYDROARM_FMU_DIR; `cargo xtask package` makes them). The driver is crates/golden's
# `hydroarm-steps`. Deterministic: the same FMUs give the same counts.
#
#   scripts/instructions.sh [N]     (default N = 1000)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
n="${1:-1000}"
cargo build --release -q -p hydroarm-golden --bin hydroarm-steps
out="target/callgrind"
mkdir -p "$out"
file="$out/callgrind.out.steps-$n"
valgrind --tool=callgrind --callgrind-out-file="$file" target/release/hydroarm-steps "$n" > "$out/steps-$n.txt" 2> "$out/valgrind-$n.txt"
cat "$out/steps-$n.txt"
callgrind_annotate --inclusive=yes "$file" > "$out/annotate-$n.txt"
for f in hydroarm_steps::plant_step hydroarm_steps::controller_step; do
    ir="$(grep -E "[: ]$f( |$)" "$out/annotate-$n.txt" | head -1 | awk '{gsub(",", "", $1); print $1}')"
    if [ -z "$ir" ]; then
        echo "instructions.sh: no $f in $out/annotate-$n.txt" >&2
        exit 1
    fi
    awk -v f="$f" -v ir="$ir" -v n="$n" 'BEGIN { printf "%-40s %14d Ir in %d steps, %10.1f Ir per step\n", f, ir, n, ir / n }'
done
