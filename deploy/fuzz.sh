#!/usr/bin/env bash
# Runs showme's libFuzzer harnesses (tests/fuzz/) for a fixed time each, two at a time (the
# machines have two cores), and exits non-zero if any of them found a crash, a sanitizer report,
# a hang or an out-of-memory. Builds the fuzz preset (Clang) first when needed.
#
#   deploy/fuzz.sh [--seconds N] [--out DIR] [harness...]
#
# harness: pose_stream scene_description marker_map camera_calibration behavior_tree_xml
# dds_samples (default: all). Each runs on a copy of tests/fuzz/corpus/<harness>/ in DIR
# (default build-fuzz/fuzz-runs/<date-time>), so the committed seeds are never modified; what it
# finds is written to DIR/<harness>/artifacts/, its output to DIR/<harness>.log.
set -euo pipefail
exec </dev/null

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
all_harnesses=(pose_stream scene_description marker_map camera_calibration behavior_tree_xml dds_samples)
seconds=600
out=""
harnesses=()

usage() { sed -n '2,11p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2; exit 2; }

while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) [ $# -ge 2 ] || usage; seconds="$2"; shift 2 ;;
    --out) [ $# -ge 2 ] || usage; out="$2"; shift 2 ;;
    -h|--help) usage ;;
    -*) echo "fuzz: unknown option $1" >&2; usage ;;
    *) harnesses+=("$1"); shift ;;
  esac
done
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz: --seconds needs a positive whole number, not '$seconds'" >&2; exit 2; }
[ ${#harnesses[@]} -gt 0 ] || harnesses=("${all_harnesses[@]}")
for harness in "${harnesses[@]}"; do
  [[ " ${all_harnesses[*]} " == *" $harness "* ]] || { echo "fuzz: unknown harness '$harness' (${all_harnesses[*]})" >&2; exit 2; }
done

cd "$repo"
# DDS never runs on Cyclone's built-in default (every interface, multicast).
export CYCLONEDDS_URI="${CYCLONEDDS_URI:-file://$repo/deploy/cyclonedds/loopback.xml}"
# A UBSan report aborts (the code is built with -fno-sanitize-recover); a stack makes it readable.
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"

[ -f build-fuzz/CMakeCache.txt ] || cmake --preset fuzz
cmake --build --preset fuzz

out="${out:-$repo/build-fuzz/fuzz-runs/$(date +%Y%m%d-%H%M%S)}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
echo "fuzz: ${#harnesses[@]} harness(es), ${seconds} s each, two at a time; output and artifacts in $out"

# One harness: its own corpus copy and artifact directory; the exit status says whether it found
# anything (libFuzzer exits non-zero on a crash, a timeout, an OOM or a leak).
run_harness() {
  local harness="$1" dir="$out/$1"
  mkdir -p "$dir/artifacts"
  rm -rf "$dir/corpus"
  cp -R "tests/fuzz/corpus/$harness" "$dir/corpus"
  local dict=()
  [ -f "tests/fuzz/$harness.dict" ] && dict=("-dict=tests/fuzz/$harness.dict")
  local status=0
  # close_fd_mask=1: the libraries' stdout logging would only bury libFuzzer's stderr report.
  "build-fuzz/bin/fuzz_$harness" "$dir/corpus" "${dict[@]}" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -close_fd_mask=1 \
    -artifact_prefix="$dir/artifacts/" >"$out/$harness.log" 2>&1 || status=$?
  if [ -n "$(ls -A "$dir/artifacts")" ] && [ "$status" -eq 0 ]; then status=1; fi
  echo "$status" >"$dir/status"
}

running=0
for harness in "${harnesses[@]}"; do
  if [ "$running" -ge 2 ]; then
    wait -n || true
    running=$((running - 1))
  fi
  echo "fuzz: starting $harness"
  run_harness "$harness" &
  running=$((running + 1))
done
wait || true

failed=0
printf '%-20s %8s %12s  %s\n' harness seconds executions result
for harness in "${harnesses[@]}"; do
  log="$out/$harness.log"
  status="$(cat "$out/$harness/status" 2>/dev/null || echo 1)"
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  took="$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)"
  if [ "$status" -eq 0 ]; then
    result="no finding"
  else
    result="FINDING (exit $status): see $log and $out/$harness/artifacts/"
    failed=1
  fi
  printf '%-20s %8s %12s  %s\n' "$harness" "${took:--}" "${execs:--}" "$result"
done
exit "$failed"
