#!/usr/bin/env bash
# Runs every libFuzzer binary of a build made with -DHAMILTON_BUILD_FUZZERS=ON for a bounded
# time each, starting from the committed corpus (copied, so the run adds nothing to the
# repository). Any finding stops the run with a non-zero exit; the input is left as
# crash-*/leak-*/timeout-* in the work folder (add it to tests/fuzz/corpus/<name> as a
# reproducer once fixed).
#   usage: run_fuzzers.sh BUILD_DIR [SECONDS_EACH (default 30)]
set -euo pipefail
build=$(cd "$1" && pwd)
seconds=${2:-30}
here=$(cd "$(dirname "$0")" && pwd)
work="$build/fuzz-work"
mkdir -p "$work"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
found=0
for corpus in "$here"/corpus/*/; do
  name=$(basename "$corpus")
  for bin in "$build/tests/fuzz/fuzz_${name}" "$build/tests/fuzz/fuzz_${name}_native"; do
    [ -x "$bin" ] || { echo "missing fuzzer $bin" >&2; exit 1; }
    run="$work/$(basename "$bin")"
    rm -rf "$run" && mkdir -p "$run/corpus" && cp "$corpus"/* "$run/corpus/"
    echo "-- $(basename "$bin"): ${seconds} s from $(ls "$corpus" | wc -l) seeds"
    if ! (cd "$run" && "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
            corpus > log.txt 2>&1); then
      echo "FINDING in $(basename "$bin"):" >&2
      tail -40 "$run/log.txt" >&2
      found=1
    else
      grep -E "stat::number_of_executed_units|Done [0-9]+ runs" "$run/log.txt" | tail -2
    fi
  done
done
exit $found
