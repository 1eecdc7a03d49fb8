#!/usr/bin/env bash
# Runs every libFuzzer binary of a build made with -DHAMILTON_BUILD_FUZZERS=ON for a bounded
# time each, starting from the committed corpus (copied, so the run adds nothing to the
# repository), JOBS of them at a time. Any finding makes the run exit non-zero once all have
# run; the input is left as crash-*/leak-*/timeout-* in the work folder (add it to
# tests/fuzz/corpus/<name> as a reproducer once fixed).
#   usage: run_fuzzers.sh BUILD_DIR [SECONDS_EACH (default 30)] [JOBS (default 2)]
set -euo pipefail
build=$(cd "$1" && pwd)
seconds=${2:-30}
jobs=${3:-2}
here=$(cd "$(dirname "$0")" && pwd)
work="$build/fuzz-work"
mkdir -p "$work"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

# One fuzzer from its corpus; writes its verdict to $run/verdict (ok or finding).
fuzz_one() {
  local bin=$1 corpus=$2
  local run="$work/$(basename "$bin")"
  rm -rf "$run" && mkdir -p "$run/corpus" && cp "$corpus"/* "$run/corpus/"
  if (cd "$run" && "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
        corpus > log.txt 2>&1); then
    echo ok > "$run/verdict"
  else
    echo finding > "$run/verdict"
  fi
}

bins=()
for corpus in "$here"/corpus/*/; do
  name=$(basename "$corpus")
  for bin in "$build/tests/fuzz/fuzz_${name}" "$build/tests/fuzz/fuzz_${name}_native"; do
    [ -x "$bin" ] || { echo "missing fuzzer $bin" >&2; exit 1; }
    bins+=("$bin|$corpus")
  done
done

running=0
for entry in "${bins[@]}"; do
  bin=${entry%%|*}
  corpus=${entry#*|}
  echo "-- $(basename "$bin"): ${seconds} s from $(ls "$corpus" | wc -l) seeds"
  fuzz_one "$bin" "$corpus" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait

found=0
for entry in "${bins[@]}"; do
  bin=${entry%%|*}
  run="$work/$(basename "$bin")"
  if [ "$(cat "$run/verdict" 2>/dev/null)" != ok ]; then
    echo "FINDING in $(basename "$bin"):" >&2
    tail -40 "$run/log.txt" >&2
    found=1
  else
    echo "$(basename "$bin"): $(grep -E "Done [0-9]+ runs" "$run/log.txt" | tail -1)"
  fi
done
exit $found
