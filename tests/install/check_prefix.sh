#!/usr/bin/env bash
# tests/install/check_prefix.sh [BUILD_DIR]  (default build/release; as root)
# `cmake --install` into a prefix, the prefix moved elsewhere, the source and
# build trees hidden: the moved prefix's poecal draws the demo's robots, its
# --version works, and examples/calibrate-from-cpp builds against it and runs.
set -euo pipefail
source=$(cd "$(dirname "$0")/../.." && pwd)
build=$(realpath "${1:-$source/build/release}")
. "$source/tests/install/demo_check.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

(cd "$work" && "$build/app/poecal" demo --out reference > /dev/null 2>&1)
cmake --install "$build" --prefix "$work/installed" > /dev/null
mv "$work/installed" "$work/moved"
prefix=$work/moved

check_version "$prefix/bin/poecal" "$prefix/share/poecal"
check_demo "$prefix/bin/poecal" "$work/reference" "$source" "$work/run"

# The example is copied out of the source tree, as a user would start from it.
cp -r "$source/examples/calibrate-from-cpp" "$work/example"
run_hidden "$source" sh -c 'cmake -S "$1" -B "$1/build" -G Ninja -DCMAKE_PREFIX_PATH="$2" > /dev/null &&
  cmake --build "$1/build" > /dev/null && cd "$1" && build/calibrate_from_cpp out' \
  sh "$work/example" "$prefix"
echo "ok: examples/calibrate-from-cpp built against $prefix and ran"
