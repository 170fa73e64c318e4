#!/bin/bash
# Remakes the test data: measurement CSVs simulated by poecal and the
# result.json / compare.json / run_log.json that poecal writes from
# them. Usage: make_data.sh POECAL_BINARY. Writes beside this script; golden/
# is not made here: it holds result.json of `poecal demo` and compare.json and
# run_log.json of `poecal compare --trials 10`.
set -euo pipefail
P=$(realpath "$1")
DATA=$(cd "$(dirname "$0")" && pwd)
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"

sim() { "$P" simulate "$@" >/dev/null; }
# calibrate CASE ARGS...: result.json into $DATA/CASE/
calibrate() {
  local name=$1; shift
  "$P" calibrate --no-report --no-render --out "out-$name" "$@" >/dev/null
  mkdir -p "$DATA/$name"
  cp "out-$name/result.json" "$DATA/$name/result.json"
}
# compare CASE ARGS...: compare.json and run_log.json into $DATA/CASE/
compare() {
  local name=$1; shift
  "$P" compare --no-report --threads 1 --out "out-$name" "$@" >/dev/null 2>&1
  mkdir -p "$DATA/$name"
  cp "out-$name/compare.json" "out-$name/run_log.json" "$DATA/$name/"
}
input() { mkdir -p "$DATA/inputs"; cp "$1" "$DATA/inputs/$1"; }

sim --robot ur5 --kind point --poses 40 --noise gauss:1e-4,0 --seed 3 --actual-seed 4 --out point.csv
sim --robot ur5 --kind point --poses 15 --seed 5 --actual-seed 4 --out point_ver.csv
sim --robot ur5 --kind pose --poses 30 --noise gauss:1e-4,1e-3 --seed 6 --actual-seed 4 --out pose.csv
sim --robot ur5 --kind pose --poses 15 --seed 7 --actual-seed 4 --out pose_ver.csv
sim --robot ur5 --kind smr3 --poses 30 --noise smr:5e-5 --seed 8 --actual-seed 4 --out smr3.csv
sim --robot ur5 --kind smr3 --poses 12 --seed 9 --actual-seed 4 --out smr3_ver.csv
sim --robot ur5 --kind points --points 5 --poses 25 --noise gauss:2e-5,0 --seed 10 --actual-seed 4 --out points5.csv
sim --robot scara --kind pose --poses 25 --noise gauss:1e-4,1e-3 --seed 11 --actual-seed 4 --out scara.csv
sim --robot scara --kind pose --poses 10 --seed 12 --actual-seed 4 --out scara_ver.csv
# One pose of the rigid body moved by 3 mm in x (its first point): a bad pose.
awk -F, 'BEGIN{OFS=","} NR==8 {$7 = $7 + 0.003} {print}' points5.csv > points5_bad.csv
# Joint 4 held still: its parameters are not identifiable (hints).
awk -F, 'BEGIN{OFS=","} NR>1 {$4 = 0.3} {print}' scara.csv > scara_joint4_still.csv
for f in point.csv point_ver.csv pose.csv pose_ver.csv smr3.csv smr3_ver.csv points5.csv points5_bad.csv scara.csv scara_ver.csv scara_joint4_still.csv; do
  input "$f"
done

calibrate point --robot ur5 --calibration point.csv
calibrate point_register --robot ur5 --calibration point.csv --verification point_ver.csv --register
calibrate pose_robust --robot ur5 --calibration pose.csv --verification pose_ver.csv --method robust
calibrate pose_dh --robot ur5 --calibration pose.csv --verification pose_ver.csv --method dh
calibrate pose_cm3 --robot ur5 --calibration pose.csv --method cm3
calibrate pose_references --robot ur5 --calibration pose.csv --verification pose_ver.csv \
  --reference "A=1.5" --reference "B=2" --reference "label with = sign=0.25"
calibrate pose_point_verification --robot ur5 --calibration pose.csv --verification point_ver.csv --method mim
calibrate smr3_register --robot ur5 --calibration smr3.csv --verification smr3_ver.csv --register --method tim
calibrate points5 --robot ur5 --calibration points5.csv --verification pose_ver.csv
calibrate points5_bad --robot ur5 --calibration points5_bad.csv
calibrate scara_unidentifiable --robot scara --calibration scara_joint4_still.csv --no-register
calibrate scara --robot scara --calibration scara.csv --verification scara_ver.csv --sigma 1e-4,1e-3

compare compare_point --kind point --trials 3 --poses 30 --verification 10
compare compare_smr3 --kind smr3 --methods ml,tim --trials 2 --poses 30 --verification 10
compare compare_scara --robot scara --trials 2 --poses 20 --verification 10 --noise uniform:1e-4,1e-3 --max-iterations 5
compare compare_failures --robot ur5 --methods ml,cm3,dh --noise gauss:0.2,2 --poses 6 --verification 5 --trials 2
compare compare_noise_free --robot ur5 --methods ml,cm2 --noise none --poses 20 --verification 5 --trials 2
