#!/usr/bin/env bash
# The whole test suite: the FMU packages first (the harness tests and the regression check
# run on them), Rust unit/integration tests (benchmarks run once as tests), the header
# staleness check, the harness's files for the Python side, then fmpy, ctypes and C tests.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
cargo xtask package
cargo test --workspace --all-targets --release
cargo xtask header --check
# Harness: the files the external-master tests read, and the regression check of every
# Table 2 metric against the committed baseline (exit code 4 on a difference).
cargo build --release -p hydroarm
status=0
target/release/hydroarm compare --json target/hydroarm/report.json --out target/hydroarm \
    --check-baseline crates/harness/baseline/table2.json > target/hydroarm-compare.txt 2>&1 || status=$?
if [ "$status" != 0 ]; then
    cat target/hydroarm-compare.txt
    exit "$status"
fi
grep "regression check" target/hydroarm-compare.txt
# The same check for the other scenarios of crates/harness/baseline/SCENARIOS (their own
# report and figures, so that target/hydroarm/report.json stays table2's).
for s in $(grep -v '^table2$' crates/harness/baseline/SCENARIOS); do
    target/release/hydroarm compare -s "$s" --json "target/hydroarm/$s.json" --out "target/hydroarm/$s" \
        --check-baseline "crates/harness/baseline/$s.json" > "target/hydroarm-compare-$s.txt" 2>&1 || status=$?
    if [ "$status" != 0 ]; then
        cat "target/hydroarm-compare-$s.txt"
        exit "$status"
    fi
    echo "$s: $(grep "regression check" "target/hydroarm-compare-$s.txt")"
done
target/release/hydroarm export-ssp --out target/hydroarm/table2.ssp
python="$(scripts/venv.sh)"
"$python" -m pytest tests/python -q -ra
# The documentation's generated blocks (docs/generated.md): every one CI can afford is rerun on
# the packaged FMUs and must equal the committed text; the slow ones must have unchanged inputs.
HYDROARM_DOCS_NO_BUILD=1 scripts/docs.sh --check
