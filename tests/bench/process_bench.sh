#!/usr/bin/env bash
# Times the real `poecal calibrate` process on a simulated 1000-pose kr500 pose
# file (gauss 0.5 mm / 5 mrad), 20 runs, and prints the mean in ms. Builds
# nothing. Uses hyperfine when installed, else a bash loop with date +%s%N.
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
cmd=("$poecal" calibrate --robot kr500 --calibration "$tmp/cal.csv" --out "$tmp/out")
"${cmd[@]}" >/dev/null  # once, so a failure shows here and the file is in the page cache

if command -v hyperfine >/dev/null; then
  hyperfine --shell=none --warmup 3 --runs "$runs" --export-csv "$tmp/times.csv" --style none \
    "$(printf "%q " "${cmd[@]}")" >/dev/null
  # CSV: command,mean,stddev,median,user,system,min,max (seconds)
  awk -F, -v runs="$runs" 'NR == 2 {
    printf "poecal calibrate, 1000 kr500 poses, %d runs (hyperfine): mean %.2f ms, stddev %.2f ms, min %.2f ms, max %.2f ms\n",
      runs, $2 * 1e3, $3 * 1e3, $7 * 1e3, $8 * 1e3 }' "$tmp/times.csv"
else
  total=0
  for ((i = 0; i < runs; ++i)); do
    start=$(date +%s%N)
    "${cmd[@]}" >/dev/null
    end=$(date +%s%N)
    total=$((total + end - start))
  done
  awk -v t="$total" -v runs="$runs" \
    'BEGIN { printf "poecal calibrate, 1000 kr500 poses, %d runs (bash loop): mean %.2f ms\n", runs, t / runs / 1e6 }'
fi
