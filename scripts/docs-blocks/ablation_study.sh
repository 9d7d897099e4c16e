#!/usr/bin/env bash
# docs blocks ablation-study (docs/ablation.md) and claims-answer (README.md): the committed
# ablation study, 200 held-out draws of scenarios/table2.toml's [ablation], run once per
# scripts/docs.py invocation (in its HYDROARM_DOCS_CACHE directory) and printed as
#   ablation_study.sh block     the study's Markdown block
#   ablation_study.sh claims    the README's table of the paper's claims (claims.py)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$root"
dir="${HYDROARM_DOCS_CACHE:-$(mktemp -d)}/ablation-study"
if [ ! -f "$dir/done" ]; then
    mkdir -p "$dir"
    printf '<!-- BEGIN generated: ablation-study -->\n<!-- END generated: ablation-study -->\n' > "$dir/block.md"
    target/release/hydroarm ablation study --draws "${DRAWS:-200}" --json "$dir/study.json" --plots "$dir/plots" \
        --markdown "$dir/block.md" > "$dir/log.txt" 2>&1 || { cat "$dir/log.txt" >&2; exit 1; }
    touch "$dir/done"
fi
case "${1:-}" in
    block) sed -e '1d' -e '$d' "$dir/block.md" ;;
    claims) python3 scripts/docs-blocks/claims.py "$dir/study.json" ;;
    *) echo "usage: $0 block|claims" >&2; exit 2 ;;
esac
