#!/usr/bin/env bash
# Regenerates the figures of README.md and docs/ with poecal itself:
#   docs/figures/make_figures.sh [POECAL]   (default build/release/app/poecal)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
poecal=$(realpath "${1:-$here/../../build/release/app/poecal}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && "$poecal" demo --out demo > /dev/null)
cp "$work/demo/figures/robot_overlay_iso.png" "$here/robot_overlay_iso.png"
echo "wrote $here/robot_overlay_iso.png"
