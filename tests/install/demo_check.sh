# Sourced by check_prefix.sh and check_deb.sh: run_hidden and check_demo.
# The checks hide the source tree (and the build tree inside it) behind an
# empty folder in a private mount namespace, as on a machine that never had
# them: root and unshare(1) are needed.

# run_hidden SOURCE_DIR COMMAND...: COMMAND with SOURCE_DIR looking empty.
run_hidden() {
  local hide=$1
  shift
  local empty
  empty=$(mktemp -d)
  unshare --mount -- sh -c 'mount --bind "$0" "$1" && shift && exec "$@"' "$empty" "$hide" "$@"
  rmdir "$empty"
}

# check_demo POECAL REFERENCE_DEMO_DIR SOURCE_DIR WORK: `POECAL demo` in an
# empty folder with the source tree hidden draws the same robots, byte for
# byte, as the build tree's demo in REFERENCE_DEMO_DIR.
check_demo() {
  local poecal=$1 reference=$2 source=$3 work=$4
  mkdir -p "$work"
  (cd "$work" && unset POECAL_ASSETS_DIR && run_hidden "$source" "$poecal" demo --out demo) 2> "$work/demo.log" ||
    { cat "$work/demo.log" >&2; return 1; }
  if grep -i "no renders\|warning" "$work/demo.log"; then
    echo "FAIL: $poecal demo warned (above)" >&2
    return 1
  fi
  local png
  for png in robot_overlay_iso.png robot_overlay_tool.png; do
    cmp "$reference/figures/$png" "$work/demo/figures/$png" ||
      { echo "FAIL: $poecal drew figures/$png unlike the build tree's poecal" >&2; return 1; }
  done
  test -s "$work/demo/report.pdf" || { echo "FAIL: no report.pdf" >&2; return 1; }
  echo "ok: $poecal demo drew the robots with the source tree out of sight"
}

# check_version POECAL ASSETS_DIR: --version runs and reads the meshes from ASSETS_DIR.
check_version() {
  local out
  out=$(env -u POECAL_ASSETS_DIR "$1" --version)
  echo "$out"
  grep -q "^assets  *$2\$" <<< "$out" || { echo "FAIL: $1 reads its meshes elsewhere than $2" >&2; return 1; }
}
