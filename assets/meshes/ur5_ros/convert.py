#!/usr/bin/env python3
"""Writes link<i>.ply here from the UR5's COLLADA meshes (README.md).

usage: convert.py MESH_TO_PLY URDF_MODEL.json BUILTIN_MODEL.json CELL_M
  URDF_MODEL.json:    poecal export --robot .../ur5_robot.urdf --base-link base --tip-link tool0 --format poe
  BUILTIN_MODEL.json: poecal export --robot ur5 --format poe
Each link's mesh, placed in {S} by the URDF's visual origin, is written in the
frame the built-in ur5 places link<i>.ply at, so that the built-in model
draws it where the URDF does.
"""
import json
import os
import subprocess
import sys

tool, urdf_json, builtin_json, cell = sys.argv[1:5]
urdf = json.load(open(urdf_json))["visuals"]
builtin = {v["link"]: v for v in json.load(open(builtin_json))["visuals"]}
here = os.path.dirname(os.path.abspath(__file__))
for v in sorted(urdf, key=lambda v: v["link"]):
    b = builtin[v["link"]]
    args = [tool, v["mesh"], os.path.join(here, "link%d.ply" % v["link"])]
    for o in (v["origin"], b["origin"]):
        args += ["%.17g" % x for x in o["position"] + o["quaternion"]]
    subprocess.run(args + [cell], check=True)
