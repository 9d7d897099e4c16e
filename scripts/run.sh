#!/usr/bin/env bash
# Builds every FMU into target/fmu and runs the main job. Until the coupled Table 2 harness
# exists, the main job runs each FMU's default experiment through hydroarm's Rust importer.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
cargo xtask package
cargo build --release --quiet -p hydroarm-fmi2-import --example simulate
for fmu in target/fmu/*.fmu; do
    target/release/examples/simulate "$fmu"
done
