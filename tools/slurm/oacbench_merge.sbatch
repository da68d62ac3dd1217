#!/usr/bin/env bash
# Merges the N shards of OUT_ROOT into OUT_ROOT/merged (docs/cluster.md):
#   sbatch --dependency=afterok:ARRAY_JOB_ID tools/slurm/oacbench_merge.sbatch OUT_ROOT N
# Exit code as `oacbench merge`: 0, or 1 when an expectation of the scenario
# fails on the merged trials, 2 when the shards do not make one run.
#SBATCH --job-name=oacbench-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: sbatch --dependency=afterok:ARRAY_JOB $0 OUT_ROOT N" >&2
  exit 2
fi
OUT="$1"
N="$2"
shards=()
for ((k = 0; k < N; ++k)); do shards+=("$OUT/shard$k"); done
exec "${OACBENCH:-oacbench}" merge "${shards[@]}" --out "$OUT/merged"
