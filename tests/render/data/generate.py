#!/usr/bin/env python3
"""Writes the render tests' meshes: the unit cube centred at the origin in
every format the tests read, and two boxes that check COLLADA's units and up
axis. Deterministic; run from any folder: python3 tests/render/data/generate.py
"""
import base64
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

# (normal, four corners counter-clockwise seen from outside)
FACES = [
    ((1, 0, 0), [(1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1)]),
    ((-1, 0, 0), [(-1, 1, -1), (-1, -1, -1), (-1, -1, 1), (-1, 1, 1)]),
    ((0, 1, 0), [(1, 1, -1), (-1, 1, -1), (-1, 1, 1), (1, 1, 1)]),
    ((0, -1, 0), [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)]),
    ((0, 0, 1), [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]),
    ((0, 0, -1), [(-1, 1, -1), (1, 1, -1), (1, -1, -1), (-1, -1, -1)]),
]
COLOR = (0.20, 0.55, 0.35)  # sRGB, a green that no default colour is


def box(size):
    """Triangles of a box with the given full extents: [(normal, (a, b, c))]."""
    tris = []
    for n, q in FACES:
        p = [tuple(0.5 * s * c for s, c in zip(size, corner)) for corner in q]
        tris.append((n, (p[0], p[1], p[2])))
        tris.append((n, (p[0], p[2], p[3])))
    return tris


def write(name, data, mode="w"):
    with open(os.path.join(HERE, name), mode + ("b" if isinstance(data, bytes) else ""), **({} if isinstance(data, bytes) else {"newline": "\n"})) as f:
        f.write(data)


def stl_ascii(tris):
    out = ["solid cube"]
    for n, (a, b, c) in tris:
        out.append("  facet normal %g %g %g" % n)
        out.append("    outer loop")
        for p in (a, b, c):
            out.append("      vertex %g %g %g" % p)
        out.append("    endloop")
        out.append("  endfacet")
    out.append("endsolid cube")
    return "\n".join(out) + "\n"


def stl_binary(tris):
    data = b"poecal test cube, binary STL".ljust(80, b" ") + struct.pack("<I", len(tris))
    for n, (a, b, c) in tris:
        data += struct.pack("<12fH", *n, *a, *b, *c, 0)
    return data


def obj(tris):
    out = ["mtllib cube.mtl", "usemtl green"]
    for _, (a, b, c) in tris:
        for p in (a, b, c):
            out.append("v %g %g %g" % p)
    for n, _ in tris:
        out.append("vn %g %g %g" % n)
    for i in range(len(tris)):
        out.append("f %d//%d %d//%d %d//%d" % (3 * i + 1, i + 1, 3 * i + 2, i + 1, 3 * i + 3, i + 1))
    return "\n".join(out) + "\n"


def ply(tris):
    """ASCII PLY without normals (the loader must make them), with vertex colours."""
    verts = [p for _, t in tris for p in t]
    out = ["ply", "format ascii 1.0", "element vertex %d" % len(verts), "property float x", "property float y",
           "property float z", "property uchar red", "property uchar green", "property uchar blue",
           "element face %d" % len(tris), "property list uchar int vertex_indices", "end_header"]
    rgb = tuple(round(255 * c) for c in COLOR)
    for p in verts:
        out.append("%g %g %g %d %d %d" % (p + rgb))
    for i in range(len(tris)):
        out.append("3 %d %d %d" % (3 * i, 3 * i + 1, 3 * i + 2))
    return "\n".join(out) + "\n"


def collada(tris, unit, up_axis):
    positions = " ".join("%g" % c for _, t in tris for p in t for c in p)
    count = 3 * len(tris)
    indices = " ".join(str(i) for i in range(count))
    return f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="u" meter="{unit}"/><up_axis>{up_axis}</up_axis></asset>
  <library_effects><effect id="fx"><profile_COMMON><technique sid="t"><lambert>
    <diffuse><color>{COLOR[0]} {COLOR[1]} {COLOR[2]} 1</color></diffuse>
  </lambert></technique></profile_COMMON></effect></library_effects>
  <library_materials><material id="mat" name="green"><instance_effect url="#fx"/></material></library_materials>
  <library_geometries><geometry id="box" name="box"><mesh>
    <source id="pos"><float_array id="pos-a" count="{3 * count}">{positions}</float_array>
      <technique_common><accessor source="#pos-a" count="{count}" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="verts"><input semantic="POSITION" source="#pos"/></vertices>
    <triangles count="{len(tris)}" material="m"><input semantic="VERTEX" source="#verts" offset="0"/><p>{indices}</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="scene"><node id="n">
    <instance_geometry url="#box"><bind_material><technique_common>
      <instance_material symbol="m" target="#mat"/></technique_common></bind_material></instance_geometry>
  </node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
"""


def gltf(tris):
    """glTF 2.0 with an embedded buffer: positions and normals; glTF is y up,
    so the cube's +z face of the other files is its +y face here (same cube)."""
    to_y_up = lambda p: (p[0], p[2], -p[1])  # inverse of the loader's (x, y, z) -> (x, -z, y)
    pos, nrm = b"", b""
    for n, t in tris:
        for p in t:
            pos += struct.pack("<3f", *to_y_up(p))
            nrm += struct.pack("<3f", *to_y_up(n))
    count = 3 * len(tris)
    uri = "data:application/octet-stream;base64," + base64.b64encode(pos + nrm).decode()
    linear = [c ** 2.2 for c in COLOR]
    return """{
  "asset": {"version": "2.0", "generator": "poecal tests/render/data/generate.py"},
  "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "material": 0}]}],
  "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [%.6f, %.6f, %.6f, 1.0], "metallicFactor": 0.0}}],
  "buffers": [{"byteLength": %d, "uri": "%s"}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": %d}, {"buffer": 0, "byteOffset": %d, "byteLength": %d}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": %d, "type": "VEC3", "min": [-0.5, -0.5, -0.5], "max": [0.5, 0.5, 0.5]},
    {"bufferView": 1, "componentType": 5126, "count": %d, "type": "VEC3"}]
}
""" % (linear[0], linear[1], linear[2], 2 * len(pos), uri, len(pos), len(pos), len(nrm), count, count)


def main():
    cube = box((1, 1, 1))
    write("cube_ascii.stl", stl_ascii(cube))
    write("cube_binary.stl", stl_binary(cube))
    write("cube.obj", obj(cube))
    write("cube.mtl", "newmtl green\nKd %.2f %.2f %.2f\n" % COLOR)
    write("cube.ply", ply(cube))
    write("cube.dae", collada(cube, 1, "Z_UP"))
    write("cube.gltf", gltf(cube))
    # the same 1 x 0.5 x 2 m box (x, y, z in poecal's z-up frame), two ways
    write("box_cm_z_up.dae", collada(box((100, 50, 200)), 0.01, "Z_UP"))
    write("box_y_up.dae", collada(box((1, 2, 0.5)), 1, "Y_UP"))
    write("not_a_mesh.stl", "this is not an STL file\n")


if __name__ == "__main__":
    main()
