#!/usr/bin/env bash
# The committed ablation study (docs/ablation.md): every rung of the ladder (C0-C5, with the
# gains committed in scenarios/table2.toml) on the 200 held-out draws of [ablation].heldout,
# the verdicts, the forest plots (target/hydroarm/plots/ablation-study/) and the JSON
# (target/hydroarm/ablation-study.json); rewrites the generated block of docs/ablation.md
# between "<!-- BEGIN generated: ablation-study -->" and "<!-- END generated: ablation-study -->".
# Builds the FMUs first (cargo xtask package) unless HYDROARM_FMU_DIR points at packaged ones.
# Re-tuning the gains is a separate step: target/release/hydroarm ablation tune --write.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
if [ -z "${HYDROARM_FMU_DIR:-}" ]; then
    cargo xtask package
fi
cargo build --release --quiet -p hydroarm
target/release/hydroarm ablation study --draws "${DRAWS:-200}" \
    --json target/hydroarm/ablation-study.json --plots target/hydroarm/plots/ablation-study \
    --markdown docs/ablation.md "$@"
