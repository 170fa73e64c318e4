#!/usr/bin/env bash
# Regenerates the simulated part of the seed corpus (corpus/*/sim-*) with
# `poecal simulate`; the hand-written seeds (corpus/*/hand-*) are kept as they are.
# Usage: tests/fuzz/make_corpus.sh build/release/app/poecal
set -euo pipefail
poecal=${1:?path of the poecal executable}
here=$(cd "$(dirname "$0")" && pwd)
c=$here/corpus
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$c"/{fuzz_measurements,fuzz_pose_rows,fuzz_smr3_rows,fuzz_point_rows,fuzz_model_json,fuzz_noise,fuzz_joints,fuzz_urdf}
for robot in ur5 kr500 scara; do
  for kind in pose smr3 point points; do
    "$poecal" simulate --robot $robot --kind $kind --poses 4 --noise gauss:1e-5,1e-5 --seed 3 --actual-seed 4 \
      --out "$tmp/$robot-$kind.csv" --write-actual "$tmp/$robot-actual.json" >/dev/null
    # fuzz_measurements.cpp: one option byte first, "@" the defaults (SI, the model unknown).
    { printf '@'; cat "$tmp/$robot-$kind.csv"; } > "$c/fuzz_measurements/sim-$robot-$kind.csv"
  done
  cp "$tmp/$robot-actual.json" "$c/fuzz_model_json/sim-$robot-actual.json"
  # URDFs written by poecal (fuzz_urdf.cpp: 3 option bytes first, "002": the
  # default chain, with the package path); the built-in meshes (assets://)
  # all become the fuzz tree's alpha/meshes/a.stl.
  "$poecal" export --robot $robot --format urdf --out "$tmp/$robot.urdf" >/dev/null
  { echo 002; sed -E 's|mesh filename="[^"]*"|mesh filename="package://alpha/meshes/a.stl"|' "$tmp/$robot.urdf"; } \
    > "$c/fuzz_urdf/sim-$robot.urdf"
done
# The row targets get the rows only: their header is built in.
for kind in pose smr3 point; do
  tail -n +2 "$tmp/ur5-$kind.csv" > "$c/fuzz_${kind}_rows/sim-ur5-$kind.csv"
done
