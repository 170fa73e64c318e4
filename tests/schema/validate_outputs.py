#!/usr/bin/python3
"""Validates every result.json and compare.json that poecal writes in a matrix
of runs against docs/schema/*.schema.json, and shows that the schemas reject a
file that drifts from them.

Usage: validate_outputs.py POECAL SCHEMA_DIR WORK_DIR

Run by Debian's /usr/bin/python3 with python3-jsonschema (JSON Schema draft
2020-12 needs jsonschema 4.0 or later; Debian 12 has 4.10.3). Exit 0 when all
checks pass, 1 otherwise, naming every error with its file and JSON path.
"""

import concurrent.futures
import copy
import json
import os
import shutil
import subprocess
import sys
import time

try:
    import jsonschema
except ImportError as error:
    sys.exit(f"FAIL: {error}: the schema test needs the Debian package python3-jsonschema "
             f"(apt-get install python3-jsonschema) for {sys.executable}")
try:
    from jsonschema import Draft202012Validator
except ImportError:
    sys.exit(f"FAIL: {jsonschema.__file__}: too old for JSON Schema draft 2020-12, which needs jsonschema 4.0 or "
             f"later (Debian 12's python3-jsonschema is 4.10.3)")

# JSON Schema calls 30.0 an integer and 30 a number. The writer puts an
# integer member as "30" and a double as "30.0", so the stricter check tells a
# member whose C++ type changed from one to the other.
_exact_types = Draft202012Validator.TYPE_CHECKER.redefine_many({
    "integer": lambda _, x: isinstance(x, int) and not isinstance(x, bool),
    "number": lambda _, x: isinstance(x, float),
})
ExactValidator = jsonschema.validators.extend(Draft202012Validator, type_checker=_exact_types)

failures = []


def read_json(path):
    with open(path) as f:
        return json.load(f)


def write_text(path, text):
    with open(path, "w") as f:
        f.write(text)


def fail(message):
    failures.append(message)
    print("FAIL: " + message, flush=True)


# ---------------------------------------------------------------- the runs

def run(poecal, work, *args, expect=0):
    """Runs poecal in `work`; a run with another exit code is a failure."""
    proc = subprocess.run([poecal, *args], cwd=work, capture_output=True, text=True)
    if proc.returncode != expect:
        fail(f"poecal {' '.join(args)}: exit {proc.returncode}, expected {expect}\n{proc.stderr.strip()}")
    return proc


def make_data(poecal, work):
    """Measurement files of every kind, a URDF, a model with a fixed joint and a smr3 file with one bad pose."""
    jobs = []
    # Point data need more poses: registering a point (register_point) takes 20 here.
    for kind, poses, extra in [("pose", 12, []), ("smr3", 12, []), ("point", 20, []), ("points", 12, []),
                               ("points3", 12, ["--points", "3"])]:
        k = "points" if kind == "points3" else kind
        jobs.append(["simulate", "--robot", "ur5", "--kind", k, *extra, "--poses", str(poses), "--noise",
                     "gauss:0.0001,0.001", "--seed", "1", "--actual-seed", "3", "--out", f"cal_{kind}.csv"])
        jobs.append(["simulate", "--robot", "ur5", "--kind", k, *extra, "--poses", "4", "--noise", "none",
                     "--seed", "2", "--actual-seed", "3", "--out", f"ver_{kind}.csv"])
    jobs.append(["export", "--model", "scara", "--format", "urdf", "--out", "scara.urdf"])
    jobs.append(["export", "--model", "ur5", "--format", "poe", "--out", "ur5.json"])
    parallel(lambda a: run(poecal, work, *a), jobs)

    # A joint that never moves: its parameters are not identifiable.
    model = read_json(os.path.join(work, "ur5.json"))
    model["joints"][5]["limits"] = [0.5, 0.5]
    model.pop("visuals", None)
    write_text(os.path.join(work, "ur5_fixed6.json"), json.dumps(model))

    # One SMR point moved 2 mm: a bad pose (rigidity.bad_poses).
    with open(os.path.join(work, "cal_smr3.csv")) as f:
        lines = f.read().splitlines()
    fields = lines[5].split(",")
    fields[6] = repr(float(fields[6]) + 0.002)
    lines[5] = ",".join(fields)
    write_text(os.path.join(work, "bad_smr3.csv"), "\n".join(lines) + "\n")

    # One point moved 5 mm: an outlier of point data (calibration.outliers without orientation).
    with open(os.path.join(work, "cal_point.csv")) as f:
        lines = f.read().splitlines()
    fields = lines[7].split(",")
    fields[6] = repr(float(fields[6]) + 0.005)
    lines[7] = ",".join(fields)
    write_text(os.path.join(work, "outlier_point.csv"), "\n".join(lines) + "\n")

    # As an instrument writes it: a time column, x and y in mm (--length-unit), z in m by its suffix (units.columns).
    with open(os.path.join(work, "cal_pose.csv")) as f:
        rows = [line.split(",") for line in f.read().splitlines()]
    x, y, z = (rows[0].index(c) for c in "xyz")
    rows[0][z] = "z[m]"
    for row in rows[1:]:
        row[x], row[y] = repr(float(row[x]) * 1000), repr(float(row[y]) * 1000)
    write_text(os.path.join(work, "units_pose.csv"),
               "".join(",".join([t] + row) + "\n" for t, row in zip(["time"] + [str(i) for i in range(len(rows))], rows)))

    parallel(lambda a: run(poecal, work, *a), [
        ["simulate", "--robot", "scara.urdf", "--kind", "pose", "--poses", "12", "--noise", "gauss:0.0001,0.001",
         "--out", "cal_scara.csv"],
        ["simulate", "--robot", "ur5_fixed6.json", "--kind", "point", "--poses", "12", "--noise", "none",
         "--out", "cal_fixed6.csv"],
    ])


def calibrations():
    """(output folder, calibrate arguments): every method on every kind, and the special cases."""
    quiet = ["--no-report", "--no-render"]
    out = []
    for kind in ["pose", "smr3", "point", "points"]:
        for method in ["tim", "mim", "ml", "robust", "cm2", "cm3", "cm4", "dh"]:
            # Robust weighs three points per pose; points data of 4 markers is a usage error.
            data = "points3" if (kind, method) == ("points", "robust") else kind
            # ml calibrates without a verification set, the others with one.
            verification = [] if method == "ml" else ["--verification", f"ver_{data}.csv"]
            out.append((f"{kind}_{method}", ["--robot", "ur5", "--calibration", f"cal_{data}.csv", *verification,
                                             "--method", method, *quiet]))
    out += [
        ("mixed_pose_point", ["--robot", "ur5", "--calibration", "cal_pose.csv", "--verification", "ver_point.csv",
                              *quiet]),
        ("mixed_point_pose", ["--robot", "ur5", "--calibration", "cal_point.csv", "--verification", "ver_pose.csv",
                              *quiet]),
        ("sigma_points_smr3", ["--robot", "ur5", "--calibration", "cal_points.csv", "--verification", "ver_smr3.csv",
                               "--sigma", "0.0001,0.001", *quiet]),
        ("sigma_pose", ["--robot", "ur5", "--calibration", "cal_pose.csv", "--sigma", "0.0001,0.001", *quiet]),
        ("register_bad_smr3", ["--robot", "ur5", "--calibration", "bad_smr3.csv", "--verification", "ver_pose.csv",
                               "--register", "--reference", "paper=0.4", "--reference", "other=1.5", *quiet]),
        ("register_point", ["--robot", "ur5", "--calibration", "cal_point.csv", "--register", *quiet]),
        ("register_robust_pose", ["--robot", "ur5", "--calibration", "cal_pose.csv", "--verification", "ver_pose.csv",
                                  "--register", "--method", "robust", *quiet]),
        ("urdf_scara", ["--robot", "scara.urdf", "--calibration", "cal_scara.csv", *quiet]),
        ("fixed_joint", ["--robot", "ur5_fixed6.json", "--calibration", "cal_fixed6.csv", *quiet]),
        ("units_pose", ["--robot", "ur5", "--calibration", "units_pose.csv", "--length-unit", "mm", *quiet]),
        ("outlier_point", ["--robot", "ur5", "--calibration", "outlier_point.csv", *quiet]),
        ("compliance_pose", ["--robot", "ur5", "--calibration", "cal_pose.csv", "--compliance", *quiet]),
        ("compliance_payload", ["--robot", "ur5", "--calibration", "cal_point.csv", "--compliance-joints", "2,3",
                                "--payload", "1.5,0,0,0.05", "--gravity", "0,0.1,-9.8", *quiet]),
        ("compliance_payload_estimated", ["--robot", "ur5", "--calibration", "cal_pose.csv", "--compliance",
                                          "--estimate-payload", *quiet]),
        # cross_validation with an orientation (pose data) and without (point data).
        ("pose_cv", ["--robot", "ur5", "--calibration", "cal_pose.csv", "--cross-validate", "3", "--cv-seed", "5",
                     *quiet]),
        ("point_cv", ["--robot", "ur5", "--calibration", "cal_point.csv", "--cross-validate", "2", *quiet]),
    ]
    return out


def comparisons():
    """Small studies: every method once (smr3), a failing baseline, point data with and without a floor."""
    common = ["--trials", "3", "--verification", "4", "--max-iterations", "5", "--no-report", "--threads", "1"]
    return [
        # Noise this large makes cm2 fail (a run with only "failure"); tim, first, must not.
        ("compare_pose", ["--robot", "ur5", "--kind", "pose", "--poses", "10", "--noise", "uniform:1,3",
                          "--methods", "tim,ml,cm2", *common]),
        ("compare_smr3", ["--robot", "ur5", "--kind", "smr3", "--poses", "6", "--noise", "smr:0.0001", *common]),
        ("compare_point", ["--robot", "ur5", "--kind", "point", "--poses", "10", "--noise", "gauss:0.0005,0.005",
                           "--methods", "tim,ml", *common]),
        # Every method that handles point data: mim is skipped. No noise, so no floor.
        ("compare_none", ["--robot", "scara", "--kind", "point", "--poses", "10", "--noise", "none", *common]),
    ]


def parallel(function, items):
    """Two at a time: the machine has two cores."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        return list(pool.map(function, items))


def write_outputs(poecal, work):
    """Runs the matrix; returns the result.json and compare.json files written."""
    make_data(poecal, work)
    jobs = [["demo", "--out", "demo"]]
    jobs += [["calibrate", *args, "--out", name] for name, args in calibrations()]
    jobs += [["compare", *args, "--out", name] for name, args in comparisons()]
    parallel(lambda a: run(poecal, work, *a), jobs)
    # report re-writes a result.json with the references it is given.
    run(poecal, work, "report", "--result", "demo/result.json", "--out", "report_demo", "--reference", "paper=0.05")

    results = [os.path.join(work, d, "result.json") for d in ["demo", "report_demo"]]
    results += [os.path.join(work, name, "result.json") for name, _ in calibrations()]
    compares = [os.path.join(work, name, "compare.json") for name, _ in comparisons()]
    for path in results + compares:
        if not os.path.isfile(path):
            fail(f"{path}: not written")
    return [p for p in results if os.path.isfile(p)], [p for p in compares if os.path.isfile(p)]


# ---------------------------------------------------------------- the checks

def errors(validator, document):
    return sorted(validator.iter_errors(document), key=lambda e: (e.json_path, e.message))


def validate(validators, path):
    """Every error of each validator, with the file and the JSON path."""
    document = read_json(path)
    seen = set()
    for validator in validators:
        for e in errors(validator, document):
            if (e.json_path, e.message) not in seen:
                seen.add((e.json_path, e.message))
                fail(f"{path}: {e.json_path}: {e.message}")
    return document


def lint(schema, name):
    """The schema's own rules: a description on every property, closed objects and required lists."""
    def walk(s, where):
        if not isinstance(s, dict):
            return
        if s.get("type") == "object" or "properties" in s:
            if s.get("type") != "object":
                fail(f"{name}: {where}: properties without type object")
            if "propertyNames" in s:
                if not isinstance(s.get("additionalProperties"), dict):
                    fail(f"{name}: {where}: a map needs a schema for its values")
            elif s.get("additionalProperties") is not False:
                fail(f"{name}: {where}: additionalProperties is not false")
            if "properties" in s and "required" not in s:
                fail(f"{name}: {where}: no required list")
            for key in s.get("required", []):
                if key not in s.get("properties", {}):
                    fail(f"{name}: {where}: required '{key}' is not a property")
            for key, sub in s.get("properties", {}).items():
                if not isinstance(sub, dict) or not sub.get("description"):
                    fail(f"{name}: {where}/properties/{key}: no description")
                walk(sub, f"{where}/properties/{key}")
        for key in ["items", "additionalProperties"]:
            walk(s.get(key), f"{where}/{key}")
        for i, sub in enumerate(s.get("anyOf", [])):
            walk(sub, f"{where}/anyOf/{i}")
    walk(schema, "#")
    for key, sub in schema.get("$defs", {}).items():
        if not sub.get("description"):
            fail(f"{name}: #/$defs/{key}: no description")
        # Definitions without a type are constraints the conditionals add, not structure.
        if "type" in sub or "anyOf" in sub:
            walk(sub, f"#/$defs/{key}")


class Coverage:
    """Which optional keys the matrix wrote and left out. A key the schema calls
    optional must be seen both ways: one written every time belongs in required,
    and one never written is a key the writer no longer has. Also checks that
    the files list their keys in the schema's order, which the docs promise."""

    def __init__(self, schema):
        self.schema = schema
        self.present = {}  # (schema location, key) -> [times present, times absent]
        self.required = {}
        self.order_errors = set()

    def resolve(self, s, where):
        while "$ref" in s:
            where = s["$ref"]
            s = self.schema["$defs"][where.split("/")[-1]]
        return s, where

    def walk(self, s, value, where="#"):
        s, where = self.resolve(s, where)
        for i, branch in enumerate(s.get("anyOf", [])):
            b, _ = self.resolve(branch, where)
            if (b.get("type") == "null") == (value is None):
                self.walk(branch, value, f"{where}/anyOf/{i}")
        if isinstance(value, dict):
            listed = list(s.get("properties", {}))
            if listed and [k for k in value if k in listed] != [k for k in listed if k in value]:
                self.order_errors.add(f"{where}: keys in the order {list(value)}, not the schema's {listed}")
            for key, sub in s.get("properties", {}).items():
                counts = self.present.setdefault((where, key), [0, 0])
                self.required[(where, key)] = key in s.get("required", [])
                counts[0 if key in value else 1] += 1
                if key in value:
                    self.walk(sub, value[key], f"{where}/properties/{key}")
            if isinstance(s.get("additionalProperties"), dict):
                for v in value.values():
                    self.walk(s["additionalProperties"], v, f"{where}/additionalProperties")
        elif isinstance(value, list) and "items" in s:
            for v in value:
                self.walk(s["items"], v, f"{where}/items")

    def check(self, name):
        for message in sorted(self.order_errors):
            fail(f"{name}: {message}")
        for (where, key), (present, absent) in sorted(self.present.items()):
            if self.required[(where, key)]:
                continue
            if not present:
                fail(f"{name}: {where}: optional '{key}' was never written by the matrix")
            if not absent:
                fail(f"{name}: {where}: optional '{key}' was written by every run: required, or a case missing")


def check_report(work):
    """`report --reference` writes the result it read, with the references given (mm on the command line)."""
    before = read_json(os.path.join(work, "demo", "result.json"))
    after = read_json(os.path.join(work, "report_demo", "result.json"))
    references = after.pop("references", None)
    if after != before:
        fail("report_demo/result.json: differs from demo/result.json in more than its references")
    if not (references and len(references) == 1 and references[0]["label"] == "paper"
            and abs(references[0]["position_rms_m"] - 0.05e-3) < 1e-15):
        fail(f"report_demo/result.json: references {references}, expected paper at 0.05 mm")


def mutants(result, compare):
    """Small drifts from what the writer writes, each with where it must be reported."""
    def mutate(document, change):
        d = copy.deepcopy(document)
        change(d)
        return d

    r, c = result, compare
    yield "result: a key the writer does not write", "$", mutate(r, lambda d: d.update(comment="x"))
    yield "result: an extra nested key", "$.calibration.after.position_m", mutate(
        r, lambda d: d["calibration"]["after"]["position_m"].update(median=0.0))
    yield "result: a string for an integer", "$.calibration.poses", mutate(
        r, lambda d: d["calibration"].update(poses="30"))
    yield "result: a double for an integer", "$.parameter_count", mutate(
        r, lambda d: d.update(parameter_count=float(d["parameter_count"])))
    yield "result: null for a number", "$.floor.position_rms_m", mutate(
        r, lambda d: d["floor"].update(position_rms_m=None))
    yield "result: a required key missing", "$", mutate(r, lambda d: d.pop("identifiability"))
    yield "result: an unknown method", "$.method", mutate(r, lambda d: d.update(method="ML"))
    yield "result: another schema version", "$.schema", mutate(r, lambda d: d.update(schema="poecal.result/2"))
    yield "result: an error vector of two coordinates", "$.calibration.per_pose.before.position_vector_m[0]", mutate(
        r, lambda d: d["calibration"]["per_pose"]["before"]["position_vector_m"][0].pop())
    yield "result: an orientation for point data", "$.calibration.before", mutate(
        r, lambda d: d["calibration"].update(kind="point"))
    yield "compare: a failed run with results", "$.trials[0].runs[0]", mutate(
        c, lambda d: d["trials"][0]["runs"][0].update(failure="diverged"))
    yield "compare: a negative seed", "$.settings.seed", mutate(c, lambda d: d["settings"].update(seed=-1))
    yield "compare: a spread key missing", "$.summary[0].iterations", mutate(
        c, lambda d: d["summary"][0]["iterations"].pop("median"))


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    poecal, schema_dir, work = os.path.abspath(sys.argv[1]), sys.argv[2], os.path.abspath(sys.argv[3])
    start = time.monotonic()
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)

    schemas = {}
    for name in ["result", "compare"]:
        path = os.path.join(schema_dir, f"{name}.schema.json")
        schemas[name] = read_json(path)
        try:
            Draft202012Validator.check_schema(schemas[name])
        except jsonschema.exceptions.SchemaError as e:
            fail(f"{path}: not a valid draft 2020-12 schema: {e.json_path}: {e.message}")
            return 1
        lint(schemas[name], path)
    validators = {n: [Draft202012Validator(s), ExactValidator(s)] for n, s in schemas.items()}

    results, compares = write_outputs(poecal, work)
    coverage = {n: Coverage(s) for n, s in schemas.items()}
    for name, paths in [("result", results), ("compare", compares)]:
        for path in paths:
            coverage[name].walk(schemas[name], validate(validators[name], path))
        coverage[name].check(f"{name}.schema.json")
    print(f"validated {len(results)} result.json and {len(compares)} compare.json files")
    check_report(work)

    # The schemas must reject what the writer does not write.
    result = read_json(os.path.join(work, "pose_ml", "result.json"))
    compare = read_json(os.path.join(work, "compare_pose", "compare.json"))
    if compare["trials"][0]["runs"][0].get("failure"):
        fail("compare_pose: the first run of trial 0 failed; the mutant needs a run with results")
    for what, where, document in mutants(result, compare):
        name = what.split(":")[0]
        found = [e for v in validators[name] for e in v.iter_errors(document)]
        if not found:
            fail(f"accepted: {what}")
        # At or below `where`: releases of jsonschema differ on the path of a false schema's error.
        elif not any(e.json_path == where or e.json_path.startswith((where + ".", where + "[")) for e in found):
            fail(f"{what}: reported at {sorted({e.json_path for e in found})}, expected {where}")
        else:
            print(f"rejected as expected: {what} ({where})")

    print(f"{time.monotonic() - start:.1f} s")
    if failures:
        print(f"{len(failures)} failure(s)")
        return 1
    print("all passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
