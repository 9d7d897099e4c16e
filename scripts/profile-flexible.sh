#!/usr/bin/env bash
# Where the flexible plant's time goes in the Table 2 closed loop (docs/benchmarks/2026-12-23-flexible.md):
# builds DualArmDynamicsFlexible from REV (default HEAD) with the counters of
# scripts/profile-flexible.patch (a copy of the source under a temporary directory; the
# product code has no counters), swaps its binary into a copy of the packaged
# target/fmu/DualArmDynamicsFlexible.fmu and runs `hydroarm run -s flexible_aluminium` with
# each preset of `hydroarm compare`. Prints, per preset and phase, the Rosenbrock-W steps
# (accepted, rejected), right-hand sides, evaluations that were not cached and W
# factorisations per 1 ms communication step, and the undamped modes of the start posture
# against the step size. Needs target/fmu (cargo xtask package) and target/release/hydroarm.
#
#   scripts/profile-flexible.sh [REV]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
rev="${1:-HEAD}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/src" "$tmp/fmu"
git -C "$root" archive "$rev" | tar -x -C "$tmp/src"
# (git archive stamps the files with the commit time: newer stamps, so that cargo rebuilds)
find "$tmp/src" -type f -exec touch {} +
patch -s -d "$tmp/src" -p1 < "$root/scripts/profile-flexible.patch"
(cd "$tmp/src" && CARGO_TARGET_DIR="$root/target/profile-flexible" cargo build -q --release -p dual-arm-dynamics-flexible-fmu)
cp "$root"/target/fmu/*.fmu "$tmp/fmu/"
python3 - "$root/target/fmu/DualArmDynamicsFlexible.fmu" "$root/target/profile-flexible/release/libDualArmDynamicsFlexible.so" "$tmp/fmu/DualArmDynamicsFlexible.fmu" <<'PY'
import sys, zipfile
src, so, dst = sys.argv[1:]
with zipfile.ZipFile(src) as zi, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as zo:
    for item in zi.infolist():
        data = open(so, "rb").read() if item.filename == "binaries/linux64/DualArmDynamicsFlexible.so" else zi.read(item.filename)
        zo.writestr(item, data)
PY
echo "REV $(git -C "$root" rev-parse --short "$rev")"
for p in conventional hybrid_itae conventional_itae hybrid_equal_effort; do
    echo "PRESET $p"
    HYDROARM_PROFILE=1 "$root/target/release/hydroarm" run -s flexible_aluminium -p "$p" --fmu-dir "$tmp/fmu" 2>&1 >/dev/null | grep '^PROFILE' || true
done | python3 -c '
import sys
phases = [(0.0, 0.5), (0.5, 1.0), (1.0, 3.0), (3.0, 5.0), (0.0, 5.0)]
cols = ["accepted", "rejected", "rhs", "evaluations", "factorisations"]
runs, modes, cur = {}, [], None
for line in sys.stdin:
    w = line.split()
    if w[0] == "REV":
        print(line.strip())
    elif w[0] == "PRESET":
        cur = w[1]; runs[cur] = {0.0: dict((c, 0) for c in cols)}
    elif w[1] == "t":
        runs[cur][round(float(w[2]), 3)] = dict((c, int(w[w.index(c) + 1])) for c in cols)
    elif w[1] in ("modes", "highest") and line not in modes:
        modes.append(line)
print("| preset | phase | " + " | ".join(c + " / ms" for c in cols) + " |")
print("| --- | --- | " + " | ".join("---" for c in cols) + " |")
for p, r in runs.items():
    for a, b in phases:
        if a not in r or b not in r:
            continue
        ms = (b - a) * 1000
        print(f"| `{p}` | [{a:g} s, {b:g} s) | " + " | ".join(f"{(r[b][c] - r[a][c]) / ms:.2f}" for c in cols) + " |")
for m in modes[:2]:
    print(m.strip())
'
