#!/usr/bin/env bash
# One shard of an oacbench run per array task (docs/cluster.md):
#   sbatch --array=0-3 tools/slurm/oacbench_shard.sbatch SCENARIO.yaml OUT_ROOT [run options...]
# Task k of an array of N writes OUT_ROOT/shard<k> with `run --shard k/N`;
# tools/slurm/submit.sh submits the array and the merge that waits for it.
# OACBENCH: the oacbench binary (default: oacbench on PATH).
#SBATCH --job-name=oacbench-shard
#SBATCH --cpus-per-task=1
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=0-(N-1) $0 SCENARIO.yaml OUT_ROOT [run options...]" >&2
  exit 2
fi
FILE="$1"
OUT="$2"
shift 2
: "${SLURM_ARRAY_TASK_ID:?submit as an array job (sbatch --array=0-N)}"
K=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
N="${SLURM_ARRAY_TASK_COUNT:?}"
exec "${OACBENCH:-oacbench}" run "$FILE" --out "$OUT/shard$K" --shard "$K/$N" -j "${SLURM_CPUS_PER_TASK:-1}" "$@"
