#!/usr/bin/env bash
# docs blocks ablation-study (docs/ablation.md), ablation-study-paper_calibrated
# (docs/calibration.md) and claims-answer (README.md): the committed ablation study, 200
# held-out draws of a scenario's [ablation], run once per scenario and per scripts/docs.py
# invocation (in its HYDROARM_DOCS_CACHE directory) and printed as
#   ablation_study.sh block [SCENARIO]   the study's Markdown block (default table2)
#   ablation_study.sh claims             the README's table of the paper's claims on table2
#                                        and paper_calibrated (claims.py)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$root"
cache="${HYDROARM_DOCS_CACHE:-$(mktemp -d)}"

study() {  # study SCENARIO: runs the study once into $cache/ablation-study-SCENARIO
    local s="$1" dir="$cache/ablation-study-$1"
    if [ ! -f "$dir/done" ]; then
        mkdir -p "$dir"
        printf '<!-- BEGIN generated: ablation-study -->\n<!-- END generated: ablation-study -->\n' > "$dir/block.md"
        target/release/hydroarm ablation study --scenario "$s" --draws "${DRAWS:-200}" --json "$dir/study.json" --plots "$dir/plots" \
            --markdown "$dir/block.md" > "$dir/log.txt" 2>&1 || { cat "$dir/log.txt" >&2; exit 1; }
        touch "$dir/done"
    fi
}

case "${1:-}" in
    block)
        study "${2:-table2}"
        sed -e '1d' -e '$d' "$cache/ablation-study-${2:-table2}/block.md" ;;
    claims)
        study table2
        study paper_calibrated
        python3 scripts/docs-blocks/claims.py "$cache/ablation-study-table2/study.json" "$cache/ablation-study-paper_calibrated/study.json" ;;
    *) echo "usage: $0 block [SCENARIO] | claims" >&2; exit 2 ;;
esac
