#!/usr/bin/env bash
# Renders one picture per object type (docs/images/objects/<type>.png): the
# object alone on the foam floor, settled by physics, seen from a close camera.
#   tools/object_pictures.sh [BUILD_DIR]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="${1:-$ROOT/build}/oacbench"
OUT="$ROOT/docs/images/objects"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
mkdir -p "$OUT"
types=$("$BIN" list | awk '/^Object types:/{f=1;next} /^$/{f=0} f{print $1}')
for t in $types; do
  cat > "$TMP/$t.yaml" <<YAML
experiment: settle
scene:
  floor: foam
  storage_box: false
  objects:
    - {type: $t, name: shown, pose: {position: [0.45, 0.0, -0.25], rpy_deg: [0, 0, 25]}}
cameras:
  stereo: {resolution: [640, 480], position: [0.80, -0.10, 0.02], look_at: [0.45, 0.0, -0.20]}
params: {max_settle_s: 1.0, energy_window_s: 0.0}
trials: 1
save_images: true
YAML
  "$BIN" run "$TMP/$t.yaml" --out "$TMP/run_$t" --jobs 1 >/dev/null
  cp "$TMP/run_$t/images/trial0000_settled_left.png" "$OUT/$t.png"
  echo "$OUT/$t.png"
done
