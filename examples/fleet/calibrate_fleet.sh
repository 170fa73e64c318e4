#!/usr/bin/env bash
# Calibrates a fleet of robots, one poecal process per robot, and writes a
# summary of the exit codes and verification errors (docs/fleet.md).
#
#   calibrate_fleet.sh [-j JOBS] [-p POECAL] FLEET OUT [-- CALIBRATE_OPTIONS...]
#       every robot, JOBS at a time with GNU parallel (Debian package
#       `parallel`; default: one job per core), then the summary
#   calibrate_fleet.sh --one [-p POECAL] FLEET OUT ROBOT [-- CALIBRATE_OPTIONS...]
#       one robot, for a task of a batch system; exits with poecal's exit code
#   calibrate_fleet.sh --summary FLEET OUT
#       the summary of what OUT holds, after the tasks of a batch system
#
# FLEET holds one folder per robot: its model (robot.json or robot.urdf),
# cal.csv, optionally ver.csv, and optionally `options`: more calibrate
# options for that robot, one per line (`--tip-link tool0`). OUT gets
# results/ROBOT/ (poecal's output folder), logs/ROBOT.log (what poecal printed),
# logs/ROBOT.exit (its exit code) and summary.csv:
#   robot,exit_code,outcome,set,position_rms_before_mm,position_rms_after_mm,
#   orientation_rms_before_mrad,orientation_rms_after_mrad,message
# read from each result.json with jq (Debian package `jq`); `set` is
# verification when the robot has ver.csv, else calibration.
# Exit code: 0 when every robot calibrated, 1 when any did not, 2 for a
# usage error.
set -euo pipefail

usage() {
  sed -n '4,11p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}

poecal=${POECAL:-poecal}
jobs=0  # GNU parallel: 0 runs as many jobs as there are cores
mode=all
case ${1:-} in
  --one) mode=one; shift ;;
  --summary) mode=summary; shift ;;
esac
while getopts 'j:p:' opt; do
  case $opt in
    j) jobs=$OPTARG ;;
    p) poecal=$OPTARG ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))

# The outcome of each exit code of poecal (docs/fleet.md).
outcome() {
  case $1 in
    0) echo ok ;;
    1) echo "internal error" ;;
    2) echo "usage error" ;;
    3) echo "bad input" ;;
    4) echo "not identifiable or diverged" ;;
    '') echo "not run" ;;
    *) echo "killed or crashed" ;;
  esac
}

robot_model() {
  local dir=$1
  for f in robot.json robot.urdf; do
    [[ -f $dir/$f ]] && { echo "$dir/$f"; return; }
  done
  echo "$dir/robot.json"  # missing: poecal says so, with exit code 3
}

# Calibrates robot $3 of fleet $1 into $2; the rest of the arguments go to calibrate.
calibrate_one() {
  local fleet=$1 out=$2 robot=$3
  shift 3
  local dir=$fleet/$robot
  local args=(calibrate --robot "$(robot_model "$dir")" --calibration "$dir/cal.csv")
  [[ -f $dir/ver.csv ]] && args+=(--verification "$dir/ver.csv")
  if [[ -f $dir/options ]]; then
    local line
    while IFS= read -r line; do
      [[ -n $line && $line != \#* ]] && args+=("$line")
    done < "$dir/options"
  fi
  mkdir -p "$out/results" "$out/logs"
  local code=0
  "$poecal" "${args[@]}" "$@" --out "$out/results/$robot" > "$out/logs/$robot.log" 2>&1 || code=$?
  echo "$code" > "$out/logs/$robot.exit.tmp"
  mv "$out/logs/$robot.exit.tmp" "$out/logs/$robot.exit"
  return "$code"
}

robots() {
  local d
  for d in "$1"/*/; do
    [[ -f $d/cal.csv ]] && basename "$d"
  done
}

# A CSV field: quoted, with its quotes doubled, when it holds a comma or a quote.
csv_field() {
  if [[ $1 == *[,\"]* ]]; then
    local s=${1//\"/\"\"}
    printf '"%s"' "$s"
  else
    printf '%s' "$1"
  fi
}

summary_row() {
  local out=$1 robot=$2 code=""
  [[ -f $out/logs/$robot.exit ]] && code=$(< "$out/logs/$robot.exit")
  local numbers=",,,," message=""
  local result=$out/results/$robot/result.json
  if [[ $code == 0 && -f $result ]]; then
    # mm and mrad of the verification set's RMS, or of the calibration set's without one
    numbers=$(jq -r '(if .verification then "verification" else "calibration" end) as $set
      | (.verification // .calibration) as $s
      | [$set, ($s.before.position_m.rms * 1000), ($s.after.position_m.rms * 1000),
         ($s.before.orientation_rad.rms // empty | . * 1000),
         ($s.after.orientation_rad.rms // empty | . * 1000)]
      | (. + ["", ""])[0:5] | map(tostring) | join(",")' "$result")
  elif [[ -f $out/logs/$robot.log ]]; then
    message=$(grep -m1 '^poecal: error:' "$out/logs/$robot.log" || tail -n1 "$out/logs/$robot.log" || true)
    message=${message#poecal: error: }
  fi
  printf '%s,%s,%s,%s,%s\n' "$(csv_field "$robot")" "$code" "$(outcome "$code")" "$numbers" "$(csv_field "$message")"
}

write_summary() {
  local fleet=$1 out=$2 failed=0 robot
  local header=robot,exit_code,outcome,set,position_rms_before_mm,position_rms_after_mm
  header+=,orientation_rms_before_mrad,orientation_rms_after_mrad,message
  mkdir -p "$out"
  {
    echo "$header"
    while IFS= read -r robot; do
      summary_row "$out" "$robot"
    done < <(robots "$fleet")
  } > "$out/summary.csv.tmp"
  mv "$out/summary.csv.tmp" "$out/summary.csv"
  while IFS= read -r robot; do
    [[ -f $out/logs/$robot.exit && $(< "$out/logs/$robot.exit") == 0 ]] || failed=$((failed + 1))
  done < <(robots "$fleet")
  echo "$(robots "$fleet" | wc -l) robots, $failed not calibrated: $out/summary.csv"
  ((failed == 0))
}

case $mode in
  one)
    (($# >= 3)) || usage
    fleet=$1 out=$2 robot=$3
    shift 3
    [[ ${1:-} == -- ]] && shift
    calibrate_one "$fleet" "$out" "$robot" "$@"
    ;;
  summary)
    (($# == 2)) || usage
    write_summary "$1" "$2" || exit 1
    ;;
  all)
    (($# >= 2)) || usage
    fleet=$1 out=$2
    shift 2
    [[ ${1:-} == -- ]] && shift
    [[ -d $fleet ]] || { echo "calibrate_fleet.sh: no folder $fleet" >&2; exit 2; }
    for tool in parallel jq; do
      command -v $tool > /dev/null || { echo "calibrate_fleet.sh: needs $tool (apt-get install $tool)" >&2; exit 2; }
    done
    mkdir -p "$out"
    rm -f "$out"/logs/*.exit
    # One poecal process per robot; a robot's failure is in its exit file, not parallel's status.
    self=$(realpath "$0")
    robots "$fleet" | parallel --jobs "$jobs" --quote bash "$self" --one -p "$poecal" "$fleet" "$out" {} -- "$@" || true
    write_summary "$fleet" "$out" || exit 1
    ;;
esac
