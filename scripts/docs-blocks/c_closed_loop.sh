#!/usr/bin/env bash
# docs block c-closed-loop: builds examples/c/closed_loop.c against the binaries inside the
# packaged FMUs (as tests/python/test_c.py does) and prints its final tip normal forces per mode.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for id in DualArmDynamics HybridImpedanceController; do
    python3 -c 'import sys, zipfile; open(sys.argv[3], "wb").write(zipfile.ZipFile(sys.argv[1]).read(sys.argv[2]))' \
        "$root/target/fmu/$id.fmu" "binaries/linux64/$id.so" "$tmp/$id.so"
done
cc -std=c11 -Wall -Werror -I"$root/include" "$root/examples/c/closed_loop.c" -L"$tmp" \
    -l:DualArmDynamics.so -l:HybridImpedanceController.so -Wl,-rpath,"$tmp" -o "$tmp/closed_loop"
echo "| mode | final \`arm_left.tip.F_n\` | final \`arm_right.tip.F_n\` |"
echo "| --- | --- | --- |"
for mode in hybrid conventional; do
    "$tmp/closed_loop" "$mode" 2>/dev/null | tail -n 1 | python3 -c '
import sys
w = sys.stdin.read().split()
left, right = float.fromhex(w[-2]), float.fromhex(w[-1])
print(f"| '"$mode"' | {left:.4f} N | {right:.4f} N |")'
done
