#!/usr/bin/env bash
# Runs every libFuzzer target of the `asan` preset for SECONDS each (default 30)
# on a copy of its seed corpus; fails on the first crash, leak, timeout or
# invariant violation and prints the input libFuzzer saved.
#   cmake --workflow --preset asan          # builds the fuzzers beside the tests
#   tests/fuzz/run_fuzzers.sh 30            # CI (.ci/run)
#   tests/fuzz/run_fuzzers.sh 3600 fuzz_model_json   # one target, longer
# A crash input belongs in tests/fuzz/regressions/TARGET/ once fixed: the
# fuzz_replay_TARGET ctest cases replay it in every build.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${POECAL_FUZZ_BIN:-$here/../../build/asan/tests/fuzz}
seconds=${1:-30}
shift || true
targets=("$@")
if ((${#targets[@]} == 0)); then
  for d in "$here"/corpus/*/; do targets+=("$(basename "$d")"); done
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for t in "${targets[@]}"; do
  [[ -x $bin/$t ]] || { echo "run_fuzzers: $bin/$t is not built (cmake --build --preset asan)" >&2; exit 1; }
  mkdir -p "$work/$t"
  # New inputs go into the copy (the first folder); the repository's seeds stay as they are.
  if ! ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$bin/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 \
      -artifact_prefix="$work/$t-" "$work/$t" "$here/corpus/$t" > "$work/$t.log" 2>&1; then
    tail -n 40 "$work/$t.log" >&2
    for a in "$work/$t"-*; do [[ -e $a ]] && { echo "--- $a:" >&2; head -c 8192 "$a" | cat -v >&2; echo >&2; }; done
    echo "run_fuzzers: $t FAILED" >&2
    exit 1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$t.log" | grep -o '[0-9]*$' || echo '?')
  echo "$t: ${seconds} s, $runs executions, no crash"
done
