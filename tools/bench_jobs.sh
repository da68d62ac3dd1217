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
# Each line also gives the CPU time other processes used during the run (as %
# of one core, from /proc/stat minus this script's children); the medians
# count only the repetitions where that stayed at or below 10 % (all of them
# if none did, which the last line says).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BINARY="$ROOT/build/oacbench"
SCENARIO="$ROOT/scenarios/settle/foam_10_random.yaml"
TRIALS=""
REPETITIONS=3
NO_IMAGES=0
MAX_OTHERS=10   # % of a core other processes may use for a repetition to count as clean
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

# Busy and total CPU jiffies of the whole machine.
cpu_jiffies() { read -r _ a b c d e f g _ < /proc/stat; echo "$((a + b + c + d + e + f + g - d - e)) $((a + b + c + d + e + f + g))"; }
# User + system CPU seconds of this script's finished children, from bash
# `times` (second line), which must run in this shell, not in a $(...) subshell.
children_cpu() { tail -1 "$1" | awk '{ s = 0; for (i = 1; i <= 2; ++i) { split($i, p, /[ms]/); s += p[1] * 60 + p[2] } print s }'; }
HZ="$(getconf CLK_TCK)"

declare -A rates clean_rates used med
for rep in $(seq 1 "$REPETITIONS"); do
  for jobs in 1 2; do
    out="$WORK/run_j${jobs}_r${rep}"
    load="$(cut -d' ' -f1-3 /proc/loadavg)"
    times > "$WORK/times0"
    read -r busy0 total0 <<<"$(cpu_jiffies)"
    status=0
    "$BINARY" run "$SCENARIO" --out "$out" --jobs "$jobs" "${trial_args[@]}" >/dev/null 2>&1 || status=$?
    read -r busy1 total1 <<<"$(cpu_jiffies)"
    times > "$WORK/times1"
    mine0="$(children_cpu "$WORK/times0")"
    mine1="$(children_cpu "$WORK/times1")"
    ncpu="$(nproc)"
    others="$(awk -v b=$((busy1 - busy0)) -v t=$((total1 - total0)) -v hz="$HZ" -v m0="$mine0" -v m1="$mine1" -v n="$ncpu" \
      'BEGIN { wall = t / hz / n; o = b / hz - (m1 - m0); if (o < 0) o = 0; printf "%.0f", (wall > 0 ? 100 * o / wall : 0) }')"
    # Exit 1 means an expectation failed, which does not matter for timing.
    if [[ $status -ne 0 && $status -ne 1 ]]; then echo "oacbench run failed (exit $status)" >&2; exit 1; fi
    line="$(jq -r '[.trials, .timing.wall_seconds, .timing.sim_seconds, .timing.realtime_factor] | @tsv' "$out/summary.json")"
    read -r n wall sim rtf <<<"$line"
    trial_wall="$(jq -s '[.[].wall_seconds] | add' "$out/trials.jsonl")"
    longest="$(jq -s '[.[].wall_seconds] | max' "$out/trials.jsonl")"
    rate="$(awk -v n="$n" -v w="$wall" 'BEGIN {printf "%.4f", n / w}')"
    rates[$jobs]+="$rate "
    (( others <= MAX_OTHERS )) && clean_rates[$jobs]+="$rate "
    printf 'rep %d --jobs %d: %d trials in %.2f s wall = %.3f trials/s; sim %.1f s, RTF %.2f; sum of trial walls %.2f s, longest trial %.2f s; load before %s; other processes %s %% of a core\n' \
      "$rep" "$jobs" "$n" "$wall" "$rate" "$sim" "$rtf" "$trial_wall" "$longest" "$load" "$others"
  done
done

median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
words() { wc -w <<<"$1"; }
for jobs in 1 2; do
  if [[ -n "${clean_rates[$jobs]:-}" ]]; then
    used[$jobs]="$(words "${clean_rates[$jobs]}") clean"
    med[$jobs]="$(echo "${clean_rates[$jobs]}" | median)"
  else
    used[$jobs]="$(words "${rates[$jobs]}"), none clean"
    med[$jobs]="$(echo "${rates[$jobs]}" | median)"
  fi
done
echo "median trials/s (repetitions with other processes <= $MAX_OTHERS % of a core): --jobs 1 ${med[1]} (${used[1]})," \
  "--jobs 2 ${med[2]} (${used[2]}), speed-up $(awk -v a="${med[1]}" -v b="${med[2]}" 'BEGIN {printf "%.2f", b / a}')x"
