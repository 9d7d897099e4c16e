#!/usr/bin/env bash
# docs block pytest-count: how many tests `pytest tests/python` collects ($PYTHON: the test venv).
set -euo pipefail
cd "$(dirname "$0")/../.."
n="$("$PYTHON" -m pytest --collect-only -q -p no:cacheprovider tests/python | sed -nE 's/^([0-9]+) tests? collected.*/\1/p')"
[ -n "$n" ] || { echo "pytest --collect-only printed no test count" >&2; exit 1; }
echo "\`pytest tests/python\` collects $n tests (\`\$PYTHON -m pytest --collect-only -q tests/python\`)."
