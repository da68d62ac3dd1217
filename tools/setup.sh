#!/usr/bin/env bash
# Installs what oacbench needs from Debian bookworm (only the missing packages),
# makes the Python environment .venv inside the checkout with the pinned MuJoCo
# wheel (tools/requirements.txt), then configures and builds against it. Sourced by tools/run.sh and tools/test.sh;
# also usable alone: tools/setup.sh [BUILD_DIR] [extra cmake args...]
set -euo pipefail

OACBENCH_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${1:-$OACBENCH_ROOT/build}"
shift || true

PACKAGES=(
  build-essential cmake pkg-config git
  libosmesa6-dev
  libopencv-dev libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libfcl-dev libompl-dev libnlopt-cxx-dev libqhull-dev libassimp-dev libsqlite3-dev
  libcgal-dev libcgal-demo assimp-testmodels
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-venv python3-matplotlib python3-pandas python3-opencv
  slurm-wlm munge
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "oacbench setup: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null 2>&1 || { echo "need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    SUDO="sudo"
  fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The environment: Debian's interpreter with Debian's site packages (numpy,
# pandas, matplotlib, OpenCV), plus the pinned wheels from the Python package
# index. The MuJoCo wheel carries the C library and its headers, which the
# build links against (cmake/MuJoCoWheel.cmake); build/oacbench finds the
# library by its rpath, so nothing needs activating.
VENV="$OACBENCH_ROOT/.venv"
REQUIREMENTS="$OACBENCH_ROOT/tools/requirements.txt"
MUJOCO_PIN="$(sed -n 's/^mujoco==\([0-9.]*\).*/\1/p' "$REQUIREMENTS")"
if [ ! -x "$VENV/bin/python" ]; then
  echo "oacbench setup: making the Python environment $VENV"
  /usr/bin/python3 -m venv --system-site-packages "$VENV"
fi
have_mujoco() { "$VENV/bin/python" -c "import mujoco, sys; sys.exit(mujoco.__version__ != '$MUJOCO_PIN')" 2>/dev/null; }
if ! have_mujoco; then
  echo "oacbench setup: installing MuJoCo $MUJOCO_PIN into $VENV (tools/requirements.txt)"
  if ! "$VENV/bin/python" -m pip install -q --disable-pip-version-check -r "$REQUIREMENTS" || ! have_mujoco; then
    echo "oacbench setup: MuJoCo $MUJOCO_PIN is needed in $VENV and could not be installed." >&2
    echo "  It comes from the Python package index: $VENV/bin/python -m pip install mujoco==$MUJOCO_PIN" >&2
    exit 1
  fi
fi

JOBS="$(nproc 2>/dev/null || echo 2)"
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake -S "$OACBENCH_ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
elif [ $# -gt 0 ]; then
  cmake "$BUILD_DIR" "$@" >/dev/null
fi
cmake --build "$BUILD_DIR" -j"$JOBS"
