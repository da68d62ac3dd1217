#!/usr/bin/env bash
# Regenerates the metric baseline of the quick suite, tests/baselines/quick.json
# (docs/results-db.md, "Baselines"): builds oacbench, runs `suite --quick` into
# a fresh BUILD_DIR/suite-quick (the folder ctest's baseline_check_quick
# checks), saves the baseline and checks the run against it.
#   tools/update_baseline.sh [--force] [BUILD_DIR]     (default: build/)
# When an expectation of the suite fails the baseline is not written, unless
# --force (the baseline then records the failing state; fix it first if you can).
# Commit the new quick.json together with the change that moved the metrics.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
FORCE=0
if [ "${1:-}" = "--force" ]; then FORCE=1; shift; fi
BUILD="${1:-$ROOT/build}"
BASELINE="$ROOT/tests/baselines/quick.json"
[ -f "$BUILD/CMakeCache.txt" ] || cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" -j"${JOBS:-2}" --target oacbench
OUT="$BUILD/suite-quick"
rm -rf "$OUT"  # no folders of renamed or removed scenarios in the baseline
if ! "$BUILD/oacbench" suite --quick --scenarios-at-once 2 --jobs 1 --out "$OUT"; then
  if [ "$FORCE" -eq 0 ]; then
    echo "update_baseline: the quick suite failed (an expectation or the report, see FAILED above);" \
         "baseline not written (--force writes it anyway)" >&2
    exit 1
  fi
  echo "update_baseline: the quick suite failed; writing the baseline anyway (--force)" >&2
fi
"$BUILD/oacbench" baseline save "$OUT" --to "$BASELINE"
"$BUILD/oacbench" check "$OUT" --against "$BASELINE" | tail -1
