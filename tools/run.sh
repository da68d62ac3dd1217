#!/usr/bin/env bash
# Sets up and builds oacbench, then runs the default benchmark suite:
#   build/oacbench suite --out results/default
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/tools/setup.sh" "$ROOT/build"
cd "$ROOT"
status=0
"$ROOT/build/oacbench" suite --out "$ROOT/results/default" "$@" || status=$?
echo
echo "report: $ROOT/results/default/report.html"
exit $status
