#!/usr/bin/env bash
# The whole test suite: Rust unit/integration tests (benchmarks run once as tests), the
# header staleness check, the FMU packages, then fmpy, ctypes and C tests against those.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
cargo test --workspace --all-targets --release
cargo xtask header --check
cargo xtask package
python="$(scripts/venv.sh)"
"$python" -m pytest tests/python -q -ra
