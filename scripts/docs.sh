#!/usr/bin/env bash
# The documentation's generated blocks (scripts/docs.py, registry docs/generated.toml): builds
# what their commands run (the packaged FMUs, the release harness, the test venv), then
#   scripts/docs.sh            rewrites every block CI checks
#   scripts/docs.sh NAME...    rewrites these blocks (also the slow "manual" ones)
#   scripts/docs.sh --all      rewrites every block
#   scripts/docs.sh --check    fails if a block differs from a fresh run (what CI runs)
#   scripts/docs.sh --list     lists the blocks
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
if [ "${1:-}" != "--list" ]; then
    if [ "${HYDROARM_DOCS_NO_BUILD:-}" != 1 ]; then
        cargo xtask package
        cargo build --release -p hydroarm
    fi
    PYTHON="$(scripts/venv.sh)"
    export PYTHON
fi
exec python3 scripts/docs.py "$@"
