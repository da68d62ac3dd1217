#!/usr/bin/env bash
# Sets up and builds oacbench, then runs the whole test suite (ctest), which
# includes `oacbench suite --quick`. Non-zero exit on any failure.
#   tools/test.sh             Release build in build/
#   tools/test.sh --sanitize  AddressSanitizer + UBSan build in build-sanitize/
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="$ROOT/build"
EXTRA=()
if [ "${1:-}" = "--sanitize" ]; then
  BUILD="$ROOT/build-sanitize"
  EXTRA=(-DOACBENCH_SANITIZE=ON -DOACBENCH_BUILD_BENCH=OFF)
  shift
fi
"$ROOT/tools/setup.sh" "$BUILD" "${EXTRA[@]}"
cd "$BUILD"
ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" "$@"
