#!/usr/bin/env bash
# Rewrite the "measured" numbers of README.md and docs/*.md (the <!--m:key-->value markers) from
# the tests that measure them; those tests fail while a number is stale (crates/plant/tests/measured).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
HYDROARM_README_MEASURED=record cargo test --release \
    -p hydroarm-plant -p hydroarm-passive-foundation -p dual-arm-dynamics-fmu -p passive-foundation-fmu \
    -- --nocapture --test-threads 1 | tee "$log" | grep '^README-MEASURED' || true
python3 - "$log" README.md docs/*.md <<'PY'
import re, sys
values = dict(l.split()[1:3] for l in open(sys.argv[1]) if l.startswith("README-MEASURED "))
texts = {f: open(f).read() for f in sys.argv[2:]}
missing = sorted({k for t in texts.values() for k in re.findall(r"<!--m:([\w.\-]+)-->", t)} - set(values))
if missing:
    sys.exit(f"no test measured {missing}")
for f, text in texts.items():
    out = re.sub(r"<!--m:([\w.\-]+)-->[0-9eE.+\-]+", lambda m: f"<!--m:{m.group(1)}-->{values[m.group(1)]}", text)
    if out != text:
        open(f, "w").write(out)
print(f"{len(values)} measured numbers written into README.md and docs/*.md")
PY
