#!/usr/bin/env bash
# Times the real `poecal calibrate` process on a simulated 1000-pose kr500 pose
# file (gauss 0.5 mm / 5 mrad), 20 runs each, and prints the mean in ms: as run
# by default; with whichever of --no-report and --no-render the binary has
# (calibration and the JSON files only); and `poecal --help` (start-up alone:
# loading and relocating the shared libraries). Builds nothing. Uses hyperfine when installed, else a bash loop
# with date +%s%N.
#
#   tests/bench/process_bench.sh build/release/app/poecal
set -euo pipefail

if [[ $# -ne 1 || ! -x "$1" ]]; then
  echo "usage: $0 PATH/TO/poecal" >&2
  exit 2
fi
poecal=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
runs=20
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$poecal" simulate --robot kr500 --kind pose --poses 1000 --noise gauss:0.0005,0.005 --seed 1 --actual-seed 2 \
  --out "$tmp/cal.csv" >/dev/null

# time_command LABEL COMMAND...: prints "LABEL: mean ... ms".
time_command() {
  local label=$1
  shift
  "$@" >/dev/null  # once, so a failure shows here and the files are in the page cache
  if command -v hyperfine >/dev/null; then
    hyperfine --shell=none --warmup 3 --runs "$runs" --export-csv "$tmp/times.csv" --style none \
      "$(printf "%q " "$@")" >/dev/null
    # CSV: command,mean,stddev,median,user,system,min,max (seconds)
    awk -F, -v label="$label" -v runs="$runs" 'NR == 2 {
      printf "%s: mean %.2f ms (stddev %.2f, min %.2f, max %.2f; %d runs, hyperfine)\n",
        label, $2 * 1e3, $3 * 1e3, $7 * 1e3, $8 * 1e3, runs }' "$tmp/times.csv"
  else
    local total=0 start end i
    for ((i = 0; i < runs; ++i)); do
      start=$(date +%s%N)
      "$@" >/dev/null
      end=$(date +%s%N)
      total=$((total + end - start))
    done
    awk -v label="$label" -v t="$total" -v runs="$runs" \
      'BEGIN { printf "%s: mean %.2f ms (%d runs, bash loop)\n", label, t / runs / 1e6, runs }'
  fi
}

calibrate=("$poecal" calibrate --robot kr500 --calibration "$tmp/cal.csv")
time_command "poecal calibrate, 1000 kr500 poses" "${calibrate[@]}" --out "$tmp/out"
help=$("$poecal" calibrate --help 2>/dev/null || true)
quiet=()
for flag in --no-report --no-render; do
  if grep -q -- "$flag" <<<"$help"; then quiet+=("$flag"); fi
done
if ((${#quiet[@]})); then
  time_command "poecal calibrate ${quiet[*]}, 1000 kr500 poses" "${calibrate[@]}" "${quiet[@]}" --out "$tmp/out-quiet"
fi
time_command "poecal --help (start-up only)" "$poecal" --help
