#!/usr/bin/env bash
# Regenerates the committed regression baselines crates/harness/baseline/<scenario>.json
# from the packaged FMUs, one per checked scenario (the default table2, three_links,
# flexible_aluminium, flexible_soft), after an intended change of physics, controller or
# scenario. Review the diff of the JSON before committing it.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
cargo xtask package
cargo build --release -p hydroarm
for s in $(cat crates/harness/baseline/SCENARIOS); do
    target/release/hydroarm compare -s "$s" --json "target/hydroarm/$s.json" --out "target/hydroarm/$s" \
        --write-baseline "crates/harness/baseline/$s.json"
done
