#!/usr/bin/python3
"""Runs the examples of docs/*.md through poecal.

  check_examples.py SOURCE_DIR POECAL

An example is a fenced block right after `<!-- example: NAME -->`; it is
written to NAME in a folder of its page. `<!-- output of: poecal ARGS -->`
before a fenced block runs that command in the page's folder: it must print
the block on stderr and exit with 3 when the block is an error, or print it on
stdout and exit with 0. Every other example is checked below against something
poecal did not write (row counts, the built-in robot, the limits file), and an
example that nothing checks is an error, so a new example needs a check.
"""

import json
import math
import pathlib
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

EXAMPLE = re.compile(r"<!-- example: (\S+) -->\n```[a-z]*\n(.*?)^```", re.S | re.M)
OUTPUT = re.compile(r"<!-- output of: (poecal [^>]*?) -->\n```[a-z]*\n(.*?)^```", re.S | re.M)

failures = []


def fail(message):
    failures.append(message)
    print("FAIL:", message)


def run(poecal, args, cwd):
    return subprocess.run([poecal] + args, cwd=cwd, capture_output=True, text=True)


def data_rows(text):
    """Rows after the header, counted without poecal: not blank, not '#'."""
    lines = [l.strip() for l in text.splitlines()]
    content = [l for l in lines if l and not l.startswith("#")]
    return len(content) - 1


def check_outputs(page, folder, poecal, checked):
    for command, expected in OUTPUT.findall(page.read_text()):
        args = shlex.split(command)[1:]
        checked.update(a for a in args if (folder / a).is_file())
        r = run(poecal, args, folder)
        error = expected.startswith("poecal: error:")
        got, code = (r.stderr, 3) if error else (r.stdout, 0)
        if r.returncode != code or got.strip() != expected.strip():
            fail(f"{page.name}: `{command}` exited with {r.returncode} (expected {code}) and printed\n"
                 f"{got}\ninstead of\n{expected}")


def calibrate(poecal, folder, robot, data, out, extra=()):
    args = ["calibrate", "--robot", robot, "--calibration", str(data), "--no-report", "--no-render",
            "--out", out] + list(extra)
    r = run(poecal, args, folder)
    if r.returncode != 0:
        fail(f"{' '.join(args)} exited with {r.returncode}: {r.stderr}")
        return None, r
    return json.loads((folder / out / "result.json").read_text()), r


def check_measurements(poecal, folder, examples):
    """Each kind calibrates the scara: the pose count is the file's rows, and the
    data fit a robot (errors of mm before, of the rounding after)."""
    for name, kind in [("pose.csv", "pose"), ("smr3.csv", "smr3"), ("point.csv", "point"),
                       ("points.csv", "points")]:
        result, _ = calibrate(poecal, folder, "scara", name, "out-" + kind)
        if result is None:
            continue
        c = result["calibration"]
        if c["kind"] != kind or c["poses"] != data_rows(examples[name]):
            fail(f"{name}: read as {c['poses']} poses of {c['kind']} data, the page has "
                 f"{data_rows(examples[name])} rows of {kind}")
        before, after = c["before"]["position_m"]["rms"], c["after"]["position_m"]["rms"]
        if not (before > 1e-3 and after < 2e-5):
            fail(f"{name}: position RMS {before} m before, {after} m after: not a measured scara")
        if kind != "point" and not c["after"]["orientation_rad"]["rms"] < 2e-4:
            fail(f"{name}: orientation RMS {c['after']['orientation_rad']['rms']} rad after: not a measured scara")


def check_instrument(poecal, folder):
    """instrument.csv is pose.csv with its columns moved, two more, quotes, mm
    and degrees: the same poses, so the same errors pose by pose."""
    reference, _ = calibrate(poecal, folder, "scara", "pose.csv", "out-reference")
    result, r = calibrate(poecal, folder, "scara", "instrument.csv", "out-instrument")
    if result is None or reference is None:
        return
    warning = "instrument.csv:1: ignored columns 'index', 'time' (not a joint or pose column)"
    if warning not in r.stderr:
        fail(f"instrument.csv: expected the warning {warning!r}, got {r.stderr!r}")
    if result["calibration"].get("units") != {"length": "mm", "angle": "deg"}:
        fail(f"instrument.csv: result.json records the units {result['calibration'].get('units')}")
    for key in ["position_m", "orientation_rad"]:
        got = result["calibration"]["per_pose"]["before"][key]
        want = reference["calibration"]["per_pose"]["before"][key]
        # The degrees have ten digits: 1e-10 rad, far below the page's five decimals.
        if not close(got, want, 1e-8):
            fail(f"instrument.csv: errors {key} {got} differ from pose.csv's {want}")


def check_targets(poecal, folder):
    r = run(poecal, ["export", "--robot", "scara", "--format", "poe", "--out", "scara-nominal.json"], folder)
    r = r.returncode == 0 and run(poecal, ["compensate", "--robot", "scara", "--model", "scara-nominal.json",
                                           "--targets", "targets.csv", "--out", "commands.csv"], folder)
    if not r or r.returncode != 0:
        fail(f"targets.csv: compensate failed: {r.stderr if r else ''}")
        return
    rows = (folder / "commands.csv").read_text().splitlines()[1:]
    if len(rows) != 3 or any(row.split(",")[4] != "reached" for row in rows):
        fail(f"targets.csv: expected 3 reached targets, got {rows}")


def check_limits(poecal, folder):
    r = run(poecal, ["plan", "--robot", "scara", "--limits", "limits.csv", "--candidates", "200", "--select",
                     "10", "--out", "plan.csv"], folder)
    if r.returncode != 0:
        fail(f"limits.csv: plan failed: {r.stderr}")
        return
    lower, upper = [[float(v) for v in row.split(",")] for row in
                    (folder / "limits.csv").read_text().splitlines()[1:3]]
    for row in (folder / "plan.csv").read_text().splitlines()[1:]:
        q = [float(v) for v in row.split(",")]
        if any(not (lo <= v <= hi) for v, lo, hi in zip(q, lower, upper)):
            fail(f"limits.csv: planned configuration {q} is outside the limits")


def close(a, b, tolerance=1e-9):
    return len(a) == len(b) and all(math.isclose(x, y, rel_tol=0, abs_tol=tolerance) for x, y in zip(a, b))


def check_models(poecal, folder, measurements, source):
    """Each description of the scara gives the built-in scara's errors on the
    same measurements, pose by pose."""
    pose = measurements / "pose.csv"
    meshes = folder / "pkgs" / "scara_description" / "meshes"
    meshes.mkdir(parents=True, exist_ok=True)
    for mesh in (source / "assets" / "meshes" / "scara").glob("*.ply"):
        shutil.copy(mesh, meshes)
    reference, _ = calibrate(poecal, folder, "scara", pose, "out-builtin", ["--no-register"])
    urdf = ["--tip-link", "flange", "--package-path", "pkgs"]
    for name, extra in [("scara-dh.json", []), ("scara-poe.json", []), ("scara.urdf", urdf)]:
        result, r = calibrate(poecal, folder, name, pose, "out-" + name, ["--no-register"] + extra)
        if result is None or reference is None:
            continue
        if "warning" in r.stderr:
            fail(f"{name}: {r.stderr}")
        for key in ["position_m", "orientation_rad"]:
            got = result["calibration"]["per_pose"]["before"][key]
            want = reference["calibration"]["per_pose"]["before"][key]
            if not close(got, want):
                fail(f"{name}: errors {key} {got} differ from the built-in scara's {want}")
    check_urdf_meshes(poecal, folder, urdf)


def check_urdf_meshes(poecal, folder, urdf):
    """The URDF places every mesh where the built-in scara does."""
    for robot, out, extra in [("scara", "builtin-poe.json", []), ("scara.urdf", "urdf-poe.json", urdf)]:
        r = run(poecal, ["export", "--robot", robot, "--format", "poe", "--out", out] + extra, folder)
        if r.returncode != 0:
            fail(f"export {robot}: {r.stderr}")
            return
    placed = {}
    for out in ["builtin-poe.json", "urdf-poe.json"]:
        visuals = json.loads((folder / out).read_text())["visuals"]
        placed[out] = {(v["link"], pathlib.Path(v["mesh"]).name): v["origin"] for v in visuals}
    builtin, urdf_placed = placed["builtin-poe.json"], placed["urdf-poe.json"]
    if builtin.keys() != urdf_placed.keys():
        fail(f"scara.urdf: meshes {sorted(urdf_placed)} instead of {sorted(builtin)}")
        return
    for key, origin in builtin.items():
        other = urdf_placed[key]
        if not (close(origin["position"], other["position"]) and close(origin["quaternion"], other["quaternion"])):
            fail(f"scara.urdf: mesh {key} at {other}, the built-in scara's at {origin}")


def main():
    source, poecal = pathlib.Path(sys.argv[1]).resolve(), str(pathlib.Path(sys.argv[2]).resolve())
    checks = {
        "measurement-files.md": {
            "names": {"pose.csv", "smr3.csv", "point.csv", "points.csv", "targets.csv", "limits.csv",
                      "instrument.csv"},
            "run": lambda folder, ex, dirs: (check_measurements(poecal, folder, ex),
                                            check_instrument(poecal, folder),
                                            check_targets(poecal, folder), check_limits(poecal, folder)),
        },
        "model-files.md": {
            "names": {"scara-dh.json", "scara-poe.json", "scara.urdf"},
            "run": lambda folder, ex, dirs: check_models(poecal, folder, dirs["measurement-files.md"], source),
        },
    }
    with tempfile.TemporaryDirectory() as tmp:
        dirs, examples, pages = {}, {}, sorted((source / "docs").glob("*.md"))
        for page in pages:
            examples[page.name] = dict(EXAMPLE.findall(page.read_text()))
            dirs[page.name] = pathlib.Path(tmp) / page.stem
            dirs[page.name].mkdir()
            for name, text in examples[page.name].items():
                (dirs[page.name] / name).write_text(text)
        for page in pages:
            checked = set()
            check_outputs(page, dirs[page.name], poecal, checked)
            spec = checks.get(page.name, {"names": set()})
            missing = spec["names"] - examples[page.name].keys()
            unchecked = examples[page.name].keys() - spec["names"] - checked
            if missing:
                fail(f"{page.name}: the examples {sorted(missing)} that this test checks are gone")
            if unchecked:
                fail(f"{page.name}: nothing checks the examples {sorted(unchecked)}: add a check here")
            if "run" in spec:
                spec["run"](dirs[page.name], examples[page.name], dirs)
            print(f"{page.name}: {len(examples[page.name])} examples")
    if failures:
        print(f"{len(failures)} failures")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
