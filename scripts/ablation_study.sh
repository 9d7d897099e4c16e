#!/usr/bin/env bash
# The committed ablation study (docs/ablation.md) of one scenario (default table2; also
# paper_calibrated): every rung of the ladder (C0-C5, with the gains committed in the scenario
# file) on the 200 held-out draws of [ablation].heldout, the verdicts, the forest plots
# (target/hydroarm/plots/ablation-study-<scenario>/) and the JSON
# (target/hydroarm/ablation-study-<scenario>.json).
#   scripts/ablation_study.sh [SCENARIO] [more hydroarm ablation study options]
# The generated blocks of the docs (docs/ablation.md, docs/calibration.md, README.md) are
# rewritten by `scripts/docs.sh ablation-study ablation-study-paper_calibrated claims-answer`.
# Builds the FMUs first (cargo xtask package) unless HYDROARM_FMU_DIR points at packaged ones.
# Re-tuning the gains is a separate step: target/release/hydroarm ablation tune --scenario FILE --write.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
scenario="${1:-table2}"
shift || true
if [ -z "${HYDROARM_FMU_DIR:-}" ]; then
    cargo xtask package
fi
cargo build --release --quiet -p hydroarm
target/release/hydroarm ablation study --scenario "$scenario" --draws "${DRAWS:-200}" \
    --json "target/hydroarm/ablation-study-$scenario.json" --plots "target/hydroarm/plots/ablation-study-$scenario" "$@"
