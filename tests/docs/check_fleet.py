#!/usr/bin/python3
"""examples/fleet/calibrate_fleet.sh on a fleet of three simulated robots.

  check_fleet.py POECAL SCRIPT

robot-a is a ur5 measured with three SMRs, robot-b a kr500 measured as single
points, robot-c a scara whose cal.csv has a decimal comma on line 5. The
summary must give each robot poecal's own exit code (0, 0, 3), the
verification RMS of its result.json (read here with Python, not jq), and
robot-c's message; the script exits with 1 because one robot failed.
"""

import csv
import json
import math
import pathlib
import subprocess
import sys
import tempfile

failures = []


def expect(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def run(args, **kw):
    return subprocess.run([str(a) for a in args], capture_output=True, text=True, **kw)


def simulate(poecal, robot, kind, noise, poses, seed, actual_seed, out):
    r = run([poecal, "simulate", "--robot", robot, "--kind", kind, "--noise", noise, "--poses", poses,
             "--seed", seed, "--actual-seed", actual_seed, "--out", out])
    if r.returncode != 0:
        sys.exit(f"simulate failed: {r.stderr}")


def make_fleet(poecal, fleet):
    robots = {"robot-a": ("ur5", "smr3", "smr:2.5e-5", 7), "robot-b": ("kr500", "point", "gauss:5e-5,0", 8),
              "robot-c": ("scara", "pose", "gauss:5e-5,5e-4", 9)}
    for name, (robot, kind, noise, actual_seed) in robots.items():
        d = fleet / name
        d.mkdir(parents=True)
        r = run([poecal, "export", "--robot", robot, "--format", "poe", "--out", d / "robot.json"])
        if r.returncode != 0:
            sys.exit(f"export failed: {r.stderr}")
        simulate(poecal, d / "robot.json", kind, noise, 40, 1, actual_seed, d / "cal.csv")
        simulate(poecal, d / "robot.json", kind, noise, 20, 2, actual_seed, d / "ver.csv")
    # robot-c: a decimal comma in the second field of line 5
    lines = (fleet / "robot-c" / "cal.csv").read_text().splitlines()
    fields = lines[4].split(",")
    fields[1] = fields[1].replace(".", ",", 1)
    lines[4] = ",".join(fields)
    (fleet / "robot-c" / "cal.csv").write_text("\n".join(lines) + "\n")
    (fleet / "notes").mkdir()  # a folder without cal.csv is not a robot


def check_summary(out, rows):
    expect([r["robot"] for r in rows] == ["robot-a", "robot-b", "robot-c"], f"robots: {rows}")
    expect([r["exit_code"] for r in rows] == ["0", "0", "3"], f"exit codes: {[r['exit_code'] for r in rows]}")
    expect([r["outcome"] for r in rows] == ["ok", "ok", "bad input"], f"outcomes: {rows}")
    for row in rows[:2]:
        result = json.loads((out / "results" / row["robot"] / "result.json").read_text())
        ver = result["verification"]
        expect(row["set"] == "verification", f"{row['robot']}: set {row['set']}")
        for column, value in [("position_rms_before_mm", ver["before"]["position_m"]["rms"] * 1000),
                              ("position_rms_after_mm", ver["after"]["position_m"]["rms"] * 1000)]:
            expect(math.isclose(float(row[column]), value, rel_tol=1e-12),
                   f"{row['robot']}: {column} {row[column]}, result.json {value}")
        # simulated errors of 1 mm and 1 mrad per parameter; tenths of a millimetre after at most
        expect(float(row["position_rms_before_mm"]) > 1 and float(row["position_rms_after_mm"]) < 0.2,
               f"{row['robot']}: {row['position_rms_before_mm']} -> {row['position_rms_after_mm']} mm")
        expect(row["message"] == "", f"{row['robot']}: message {row['message']}")
    a, b, c = rows
    expect(float(a["orientation_rms_before_mrad"]) > 1 and float(a["orientation_rms_after_mrad"]) < 1,
           f"robot-a orientation: {a}")
    expect(b["orientation_rms_before_mrad"] == "" and b["orientation_rms_after_mrad"] == "",
           f"robot-b has point data, no orientation: {b}")
    expect(c["set"] == "" and c["position_rms_after_mm"] == "", f"robot-c has no result: {c}")
    expect("cal.csv:5:" in c["message"] and "decimal comma" in c["message"], f"robot-c message: {c['message']}")
    expect("decimal comma" in (out / "logs" / "robot-c.log").read_text(), "robot-c.log lacks poecal's message")


def main():
    poecal, script = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
    with tempfile.TemporaryDirectory() as tmp:
        fleet, out = pathlib.Path(tmp) / "fleet", pathlib.Path(tmp) / "out"
        make_fleet(poecal, fleet)
        r = run(["bash", script, "-j", "2", "-p", poecal, fleet, out, "--", "--no-report", "--no-render"])
        print(r.stdout, r.stderr)
        expect(r.returncode == 1, f"the script exited with {r.returncode}, expected 1 (one robot failed)")
        summary = (out / "summary.csv").read_text()
        print(summary)
        rows = list(csv.DictReader(summary.splitlines()))
        check_summary(out, rows)
        # A batch system's task: one robot, poecal's exit code; then the summary alone, the same.
        one = run(["bash", script, "--one", "-p", poecal, fleet, out, "robot-c", "--", "--no-report"])
        expect(one.returncode == 3, f"--one robot-c exited with {one.returncode}, expected 3")
        again = run(["bash", script, "--summary", fleet, out])
        expect(again.returncode == 1, f"--summary exited with {again.returncode}, expected 1")
        expect((out / "summary.csv").read_text() == summary, "--summary wrote another summary")
        # Without the bad robot every robot calibrates and the script says so.
        (fleet / "robot-c" / "cal.csv").unlink()
        ok = run(["bash", script, "-p", poecal, fleet, out, "--", "--no-report", "--no-render"])
        expect(ok.returncode == 0, f"two good robots: the script exited with {ok.returncode}: {ok.stderr}")
        expect(len(list(csv.DictReader((out / "summary.csv").read_text().splitlines()))) == 2,
               "two good robots: the summary does not have two rows")
    print(f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
