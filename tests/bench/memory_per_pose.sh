#!/usr/bin/env bash
# Memory of `poecal calibrate` against the number of poses: max RSS (GNU time)
# for 1e5 and 1e6 simulated UR5 poses, and the bytes per pose between them.
# Usage: tests/bench/memory_per_pose.sh build/release/app/poecal [small] [large]
set -euo pipefail
poecal=${1:?path of the poecal executable}
small=${2:-100000}
large=${3:-1000000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rss_kb() {  # max RSS in KB of a calibration of N poses
  "$poecal" simulate --robot ur5 --kind pose --poses "$1" --noise gauss:1e-5,1e-4 --out "$work/cal.csv" >/dev/null
  /usr/bin/time -f '%M %e' -o "$work/time" "$poecal" calibrate --robot ur5 --calibration "$work/cal.csv" \
    --no-report --no-render --out "$work/out" >/dev/null
  read -r kb seconds < "$work/time"
  echo "$1 poses: max RSS $((kb / 1024)) MiB, $seconds s" >&2
  echo "$kb"
}
a=$(rss_kb "$small")
b=$(rss_kb "$large")
echo "bytes per pose: $(( (b - a) * 1024 / (large - small) ))"
