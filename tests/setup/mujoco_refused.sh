#!/usr/bin/env bash
# Configuring against a missing or wrong MuJoCo stops with the version it
# needs and how to get it (cmake/MuJoCoWheel.cmake, which tools/setup.sh runs):
#   mujoco_refused.sh SOURCE_DIR WORK_DIR PINNED_VERSION
set -u
SOURCE="$1" WORK="$2" PIN="$3"
rm -rf "$WORK" && mkdir -p "$WORK"
status=0

expect_refusal() {  # NAME PYTHON WHAT_THE_MESSAGE_SAYS
  local out rc
  out="$(cmake -S "$SOURCE" -B "$WORK/build-$1" -DOACBENCH_PYTHON="$2" -DOACBENCH_BUILD_BENCH=OFF 2>&1)"
  rc=$?
  if [ $rc -eq 0 ]; then echo "FAIL $1: configured with $2"; status=1; return; fi
  out="$(tr -s ' \n' '  ' <<<"$out")"  # CMake wraps its messages
  for needle in "MuJoCo $PIN is needed" "pip install mujoco==$PIN" "$3"; do
    if ! grep -qF -- "$needle" <<<"$out"; then echo "FAIL $1: no '$needle' in:"; echo "$out"; status=1; fi
  done
  echo "ok $1"
}

# No environment at all.
expect_refusal missing "$WORK/no-such-env/bin/python" "no Python environment"
# An interpreter without the package.
mkdir -p "$WORK/empty"
printf '#!/bin/sh\nPYTHONPATH=%s PYTHONNOUSERSITE=1 exec /usr/bin/python3 -S "$@"\n' "$WORK/empty" >"$WORK/python-empty"
chmod +x "$WORK/python-empty"
expect_refusal no_package "$WORK/python-empty" "cannot import mujoco"
# Another MuJoCo version than the pinned one.
mkdir -p "$WORK/old/mujoco"
printf '__version__ = "2.2.2"\nHEADERS_DIR = "/nonexistent/include/mujoco"\n' >"$WORK/old/mujoco/__init__.py"
printf '#!/bin/sh\nPYTHONPATH=%s PYTHONNOUSERSITE=1 exec /usr/bin/python3 -S "$@"\n' "$WORK/old" >"$WORK/python-old"
chmod +x "$WORK/python-old"
expect_refusal wrong_version "$WORK/python-old" "has MuJoCo 2.2.2"
exit $status
