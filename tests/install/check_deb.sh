#!/usr/bin/env bash
# tests/install/check_deb.sh [BUILD_DIR]  (default build/release; as root)
# `cpack -G DEB` makes poecal and poecal-dev; apt-get installs both, poecal
# demo runs in an empty folder with the source tree hidden, the example builds
# against /usr, and apt-get removes both again.
set -euo pipefail
source=$(cd "$(dirname "$0")/../.." && pwd)
build=$(realpath "${1:-$source/build/release}")
. "$source/tests/install/demo_check.sh"
work=$(mktemp -d)
trap 'apt-get remove -y -qq poecal poecal-dev > /dev/null 2>&1 || true; rm -rf "$work"' EXIT

(cd "$build" && rm -f poecal*.deb && cpack -G DEB > "$work/cpack.log") || { cat "$work/cpack.log"; exit 1; }
debs=("$build"/poecal_*.deb "$build"/poecal-dev_*.deb)
for deb in "${debs[@]}"; do dpkg-deb --field "$deb" Package Version Depends; done
(cd "$work" && "$build/app/poecal" demo --out reference > /dev/null 2>&1)
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${debs[@]}" > /dev/null

check_version /usr/bin/poecal /usr/share/poecal
check_demo /usr/bin/poecal "$work/reference" "$source" "$work/run"
test -f /usr/share/man/man1/poecal.1.gz || { echo "FAIL: no man page" >&2; exit 1; }
cp -r "$source/examples/calibrate-from-cpp" "$work/example"
run_hidden "$source" sh -c 'cmake -S "$1" -B "$1/build" -G Ninja > /dev/null && cmake --build "$1/build" > /dev/null &&
  cd "$1" && build/calibrate_from_cpp out' sh "$work/example"

apt-get remove -y -qq poecal poecal-dev > /dev/null
if [ -e /usr/bin/poecal ] || [ -e /usr/share/poecal ]; then
  echo "FAIL: files left after apt-get remove" >&2
  exit 1
fi
echo "ok: the .deb packages installed, ran the demo and the example, and were removed"
