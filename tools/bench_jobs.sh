#!/usr/bin/env bash
# Trials per second of one scenario with --jobs 1 and --jobs 2 (issue 2,
# section 7, figure 3), and its real-time factor, as medians over repetitions.
#
#   tools/bench_jobs.sh [--binary PATH] [--scenario FILE] [--trials N] [--repetitions R] [--no-images]
#
# Defaults: build/oacbench, scenarios/settle/foam_10_random.yaml, the
# scenario's trial count, 3 repetitions, images as the scenario says.
# --no-images runs a copy of the scenario with save_images: false, which
# leaves out the stereo renders and PNG writes of the first trials.
# Each run's wall time is the runner's own (summary.json timing.wall_seconds:
# model compile + trials + summary), so process start-up is not counted.
# The load average is printed before each run: on a shared machine, repeat
# when it is low.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BINARY="$ROOT/build/oacbench"
SCENARIO="$ROOT/scenarios/settle/foam_10_random.yaml"
TRIALS=""
REPETITIONS=3
NO_IMAGES=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --binary) BINARY="$2"; shift 2 ;;
    --scenario) SCENARIO="$2"; shift 2 ;;
    --trials) TRIALS="$2"; shift 2 ;;
    --repetitions) REPETITIONS="$2"; shift 2 ;;
    --no-images) NO_IMAGES=1; shift ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "unknown option: $1" >&2; exit 2 ;;
  esac
done
[[ -x "$BINARY" ]] || { echo "no oacbench binary at $BINARY (build it or pass --binary)" >&2; exit 2; }

WORK="$(mktemp -d /tmp/oac_bench_jobs.XXXXXX)"
trap 'rm -rf "$WORK"' EXIT
if [[ $NO_IMAGES -eq 1 ]]; then
  # Same name, so the run is the same scenario apart from the images.
  cp "$SCENARIO" "$WORK/$(basename "$SCENARIO")"
  SCENARIO="$WORK/$(basename "$SCENARIO")"
  sed -i 's/^save_images:.*/save_images: false/' "$SCENARIO"
fi
trial_args=()
[[ -n "$TRIALS" ]] && trial_args=(--trials "$TRIALS")

echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), $(free -h | awk '/^Mem:/ {print $2}') memory"
echo "scenario: $SCENARIO ${TRIALS:+(--trials $TRIALS)}, $REPETITIONS repetitions"

declare -A rates
for rep in $(seq 1 "$REPETITIONS"); do
  for jobs in 1 2; do
    out="$WORK/run_j${jobs}_r${rep}"
    load="$(cut -d' ' -f1-3 /proc/loadavg)"
    status=0
    "$BINARY" run "$SCENARIO" --out "$out" --jobs "$jobs" "${trial_args[@]}" >/dev/null 2>&1 || status=$?
    # Exit 1 means an expectation failed, which does not matter for timing.
    if [[ $status -ne 0 && $status -ne 1 ]]; then echo "oacbench run failed (exit $status)" >&2; exit 1; fi
    line="$(jq -r '[.trials, .timing.wall_seconds, .timing.sim_seconds, .timing.realtime_factor] | @tsv' "$out/summary.json")"
    read -r n wall sim rtf <<<"$line"
    trial_wall="$(jq -s '[.[].wall_seconds] | add' "$out/trials.jsonl")"
    longest="$(jq -s '[.[].wall_seconds] | max' "$out/trials.jsonl")"
    rate="$(awk -v n="$n" -v w="$wall" 'BEGIN {printf "%.4f", n / w}')"
    rates[$jobs]+="$rate "
    printf 'rep %d --jobs %d: %d trials in %.2f s wall = %.3f trials/s; sim %.1f s, RTF %.2f; sum of trial walls %.2f s, longest trial %.2f s; load before %s\n' \
      "$rep" "$jobs" "$n" "$wall" "$rate" "$sim" "$rtf" "$trial_wall" "$longest" "$load"
  done
done

median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
m1="$(echo "${rates[1]}" | median)"
m2="$(echo "${rates[2]}" | median)"
echo "median trials/s: --jobs 1 $m1, --jobs 2 $m2, speed-up $(awk -v a="$m1" -v b="$m2" 'BEGIN {printf "%.2f", b / a}')x"
