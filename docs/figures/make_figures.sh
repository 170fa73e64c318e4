#!/usr/bin/env bash
# Regenerates the figures of README.md and docs/ with poecal itself:
#   docs/figures/make_figures.sh [POECAL]   (default build/release/app/poecal)
# It runs the demo and the commands of docs/workflow.md as the pages show
# them, and stops at the first command that fails. pdftoppm is Debian's
# poppler-utils.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
poecal=$(realpath "${1:-$here/../../build/release/app/poecal}")
[[ -x $poecal ]] || { echo "make_figures.sh: no poecal at $poecal" >&2; exit 1; }
command -v pdftoppm > /dev/null || { echo "make_figures.sh: needs pdftoppm (poppler-utils)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
poecal() { "$poecal" "$@"; }

# README.md and docs/getting-started.md: the demo, and page 1 of its report.
mkdir "$work/demo"
cd "$work/demo"
poecal demo --out demo > /dev/null
pdftoppm -png -singlefile -f 1 -l 1 -scale-to-x 800 -scale-to-y -1 demo/report.pdf page1
# docs/renders-and-reports.md: the same error field with its arrows.
poecal render --result demo/result.json --error-field --error-arrows auto --out arrows.png > /dev/null

# docs/workflow.md: plan, measure, calibrate, as the page runs them.
mkdir "$work/workflow"
cd "$work/workflow"
poecal plan --robot kr500 --kind smr3 --select 50 --sigma 2.5e-5,5e-4 --out plan.csv > /dev/null
poecal simulate --robot kr500 --kind smr3 --poses 50 --noise smr:2.5e-5 --seed 1 --actual-seed 7 \
    --out cal.csv --write-actual actual.json > /dev/null
poecal simulate --robot kr500 --kind smr3 --poses 20 --noise smr:2.5e-5 --seed 2 --actual-seed 7 \
    --out ver.csv > /dev/null
poecal calibrate --robot kr500 --calibration cal.csv --verification ver.csv --actual actual.json --out result \
    > /dev/null

copy() {
  cp "$1" "$here/$2"
  echo "wrote $here/$2"
}
copy "$work/demo/demo/figures/robot_overlay_iso.png" robot_overlay_iso.png
copy "$work/demo/demo/figures/error_field.png" demo_error_field.png
copy "$work/demo/arrows.png" demo_error_field_arrows.png
copy "$work/demo/page1.png" demo_report_summary.png
copy "$work/workflow/result/figures/per_pose_verification.png" workflow_per_pose_verification.png
copy "$work/workflow/result/figures/robot_overlay_tool.png" workflow_overlay_tool.png
