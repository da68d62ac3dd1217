#!/usr/bin/env bash
# Regenerates the experiment tables of docs/scenarios.md (section "Experiments",
# between the generated-part markers) from the parameter and metric
# declarations in src/experiments/: builds oacbench and runs
# `oacbench docs docs/scenarios.md`. ctest's docs_scenarios_in_sync fails until
# this has been run after a declaration changed; commit the page with the change.
#   tools/update_docs.sh [BUILD_DIR]     (default: build/)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$ROOT/build}"
[ -f "$BUILD/CMakeCache.txt" ] || cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" -j"${JOBS:-2}" --target oacbench
"$BUILD/oacbench" docs "$ROOT/docs/scenarios.md"
