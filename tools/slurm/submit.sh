#!/usr/bin/env bash
# Submits one oacbench run as N Slurm array tasks plus the merge that starts
# when all of them succeeded (docs/cluster.md):
#   tools/slurm/submit.sh SCENARIO.yaml OUT_ROOT N [run options, e.g. --trials 1000 --seed 7]
# Prints "array JOBID" and "merge JOBID". The merged run is OUT_ROOT/merged;
# the shards' folders OUT_ROOT/shard<k>, the job logs OUT_ROOT/slurm-*.out.
# OACBENCH (default: oacbench on PATH) and extra sbatch options in
# SBATCH_EXTRA (e.g. "--partition=long --time=2:00:00") are passed on.
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 SCENARIO.yaml OUT_ROOT N [run options...]" >&2
  exit 2
fi
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# Absolute paths: the jobs may start elsewhere, and merge re-reads the scenario.
FILE="$(realpath "$1")"
mkdir -p "$2"
OUT="$(realpath "$2")"
N="$3"
shift 3
[ "$N" -ge 1 ] 2>/dev/null || { echo "N must be a positive number" >&2; exit 2; }
if [ -n "${OACBENCH:-}" ]; then OACBENCH="$(realpath "$OACBENCH")"; export OACBENCH; fi
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_EXTRA:-} --array=0-$((N - 1)) --output="$OUT/slurm-%A_%a.out" \
        "$HERE/oacbench_shard.sbatch" "$FILE" "$OUT" "$@")
array="${array%%;*}"
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_EXTRA:-} --dependency=afterok:"$array" --kill-on-invalid-dep=yes \
        --output="$OUT/slurm-merge-%j.out" "$HERE/oacbench_merge.sbatch" "$OUT" "$N")
merge="${merge%%;*}"
echo "array $array"
echo "merge $merge"
