#!/usr/bin/env python3
"""Writes the built-in robots' link meshes (assets/meshes/<robot>/link<i>.obj).

Each robot is built from its nominal DH table (calib/core/src/builtin_robots.cpp) at q = 0:
joint housings are bevelled cylinders on the joint axes, links are capsules
along the DH offsets d_i (on axis i) and a_i (the common normal), the last
link ends in a flange whose face is the tool frame. Link i's mesh is written in
DH frame i, which is where calib/core/src/builtin_robots.cpp places it.

Pure Python 3, no dependencies; the output is deterministic. Run it from any
folder: python3 assets/meshes/generate.py
"""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
PI = math.pi
SEGMENTS = 28  # around a cylinder: smooth enough at 1280x960 with smooth normals


# ---------------------------------------------------------------- small linear algebra
def add(a, b): return [a[i] + b[i] for i in range(3)]
def sub(a, b): return [a[i] - b[i] for i in range(3)]
def mul(a, s): return [a[i] * s for i in range(3)]
def dot(a, b): return sum(a[i] * b[i] for i in range(3))
def cross(a, b): return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
def norm(a): return math.sqrt(dot(a, a))
def unit(a): return mul(a, 1.0 / norm(a))


def matmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]


def rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return [[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]]


def trans(x, y, z):
    return [[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]]


def column(T, j): return [T[0][j], T[1][j], T[2][j]]


def inverse_apply(T, p, is_direction=False):
    """T^-1 p for a rigid T."""
    d = p if is_direction else sub(p, column(T, 3))
    return [sum(T[k][i] * d[k] for k in range(3)) for i in range(3)]


def perpendiculars(axis):
    helper = [1, 0, 0] if abs(axis[0]) < 0.9 else [0, 1, 0]
    u = unit(cross(axis, helper))
    return u, cross(axis, u)


# ---------------------------------------------------------------- meshes
class Mesh:
    """Triangles with per-vertex normals, grouped by material."""

    def __init__(self):
        self.groups = {}  # material -> list of triangles [(p, n), (p, n), (p, n)]

    def tri(self, material, a, b, c):
        self.groups.setdefault(material, []).append((a, b, c))

    def quad(self, material, a, b, c, d):
        self.tri(material, a, b, c)
        self.tri(material, a, c, d)


def revolve(mesh, material, center, axis, profile, closed_start=True, closed_end=True):
    """A surface of revolution about `axis` through `center`: profile is a list
    of (axial position, radius) from one end to the other. Side normals are
    smooth along the circumference and sharp at the profile's corners."""
    u, v = perpendiculars(axis)
    rings = []
    for k in range(SEGMENTS):
        t = 2 * PI * k / SEGMENTS
        rings.append(add(mul(u, math.cos(t)), mul(v, math.sin(t))))
    for (h0, r0), (h1, r1) in zip(profile, profile[1:]):
        if r0 == 0 and r1 == 0:
            continue
        # the outward normal of the cone segment in the (radial, axial) plane
        dh, dr = h1 - h0, r1 - r0
        length = math.hypot(dh, dr)
        nr, nh = dh / length, -dr / length
        for k in range(SEGMENTS):
            e0, e1 = rings[k], rings[(k + 1) % SEGMENTS]
            p00 = add(center, add(mul(axis, h0), mul(e0, r0)))
            p01 = add(center, add(mul(axis, h0), mul(e1, r0)))
            p10 = add(center, add(mul(axis, h1), mul(e0, r1)))
            p11 = add(center, add(mul(axis, h1), mul(e1, r1)))
            n0 = add(mul(e0, nr), mul(axis, nh))
            n1 = add(mul(e1, nr), mul(axis, nh))
            mesh.quad(material, (p00, n0), (p01, n1), (p11, n1), (p10, n0))
    for h, r, sign, closed in ((profile[0][0], profile[0][1], -1, closed_start),
                               (profile[-1][0], profile[-1][1], 1, closed_end)):
        if not closed or r == 0:
            continue
        n = mul(axis, sign)
        c = add(center, mul(axis, h))
        for k in range(SEGMENTS):
            a = add(c, mul(rings[k], r))
            b = add(c, mul(rings[(k + 1) % SEGMENTS], r))
            if sign > 0:
                mesh.tri(material, (c, n), (a, n), (b, n))
            else:
                mesh.tri(material, (c, n), (b, n), (a, n))


def housing(mesh, center, axis, radius, length):
    """A joint housing: a cylinder with bevelled rims and a darker end cap."""
    b = 0.12 * radius
    h = length / 2
    revolve(mesh, "housing", center, axis,
            [(-h, radius - b), (-h + b, radius), (h - b, radius), (h, radius - b)])
    cap = 0.62 * radius
    revolve(mesh, "cap", center, axis, [(h, cap), (h + 0.04 * radius, cap * 0.96)], closed_start=False)
    revolve(mesh, "cap", center, axis, [(-h - 0.04 * radius, cap * 0.96), (-h, cap)], closed_end=False)


def capsule(mesh, a, b, radius, material="link"):
    """A tube from a to b with hemispherical ends."""
    axis = sub(b, a)
    length = norm(axis)
    axis = unit(axis)
    profile = []
    steps = 5
    for k in range(steps + 1):  # the hemisphere at a
        t = -PI / 2 + (PI / 2) * k / steps
        profile.append((radius * math.sin(t), radius * math.cos(t)))
    for k in range(steps + 1):  # the hemisphere at b
        t = (PI / 2) * k / steps
        profile.append((length + radius * math.sin(t), radius * math.cos(t)))
    revolve_smooth(mesh, material, a, axis, profile)


def revolve_smooth(mesh, material, center, axis, profile):
    """Like revolve, with normals averaged across profile corners (spheres, capsules)."""
    u, v = perpendiculars(axis)
    normals = []
    for i in range(len(profile)):
        h0, r0 = profile[max(i - 1, 0)]
        h1, r1 = profile[min(i + 1, len(profile) - 1)]
        dh, dr = h1 - h0, r1 - r0
        length = math.hypot(dh, dr)
        normals.append((dh / length, -dr / length))
    rings = [add(mul(u, math.cos(2 * PI * k / SEGMENTS)), mul(v, math.sin(2 * PI * k / SEGMENTS)))
             for k in range(SEGMENTS)]
    for i in range(len(profile) - 1):
        (h0, r0), (h1, r1) = profile[i], profile[i + 1]
        (nr0, nh0), (nr1, nh1) = normals[i], normals[i + 1]
        for k in range(SEGMENTS):
            e0, e1 = rings[k], rings[(k + 1) % SEGMENTS]
            p00 = add(center, add(mul(axis, h0), mul(e0, r0)))
            p01 = add(center, add(mul(axis, h0), mul(e1, r0)))
            p10 = add(center, add(mul(axis, h1), mul(e0, r1)))
            p11 = add(center, add(mul(axis, h1), mul(e1, r1)))
            n00 = add(mul(e0, nr0), mul(axis, nh0))
            n01 = add(mul(e1, nr0), mul(axis, nh0))
            n10 = add(mul(e0, nr1), mul(axis, nh1))
            n11 = add(mul(e1, nr1), mul(axis, nh1))
            if r0 > 0:
                mesh.tri(material, (p00, n00), (p01, n01), (p11, n11))
            if r1 > 0:
                mesh.tri(material, (p00, n00), (p11, n11), (p10, n10))


def flange(mesh, face_center, axis, radius):
    """The tool flange: a disc whose face is the tool frame's x-y plane."""
    t = 0.3 * radius
    revolve(mesh, "flange", face_center, axis,
            [(-t, radius * 0.9), (-0.15 * t, radius), (0, radius * 0.92)])
    revolve(mesh, "flange", face_center, axis, [(-2.2 * t, 0.75 * radius), (-t, 0.75 * radius)],
            closed_end=False)


# ---------------------------------------------------------------- robots
def dh_frames(rows):
    """World poses of DH frames 0..n at q = 0 (theta = offset, standard DH)."""
    T = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    frames = [T]
    for kind, a, alpha, d, offset in rows:
        T = matmul(T, matmul(matmul(rot_z(offset), trans(0, 0, d)), matmul(trans(a, 0, 0), rot_x(alpha))))
        frames.append(T)
    return frames


def build(robot):
    rows = robot["dh"]
    frames = dh_frames(rows)
    n = len(rows)
    links = [Mesh() for _ in range(n + 1)]
    # the base: a pedestal and the housing of joint 1
    rb, hb = robot["base_radius"], robot["base_height"]
    revolve(links[0], "base", [0, 0, 0], [0, 0, 1],
            [(0, 1.25 * rb), (0.12 * hb, 1.25 * rb), (0.2 * hb, rb), (hb, rb)])
    for i in range(1, n + 1):
        kind, a, alpha, d, offset = rows[i - 1]
        mesh = links[i]
        o_prev, z_prev = column(frames[i - 1], 3), column(frames[i - 1], 2)
        o_i, z_i = column(frames[i], 3), column(frames[i], 2)
        r_link = robot["link_radius"][i - 1]
        if kind == "P":
            up, down = robot["quill"]
            capsule(mesh, add(o_prev, mul(z_prev, -up)), add(o_prev, mul(z_prev, down)), r_link, "quill")
        bend = add(o_prev, mul(z_prev, d))
        start = add(o_prev, mul(z_prev, robot["link_start"][i - 1]))
        if norm(sub(bend, start)) > 1e-9 and kind == "R":
            capsule(mesh, start, bend, r_link)
        if norm(sub(o_i, bend)) > 1e-9:
            capsule(mesh, bend, o_i, r_link)
        if i < n:
            r, l = robot["housing"][i]
            if r > 0:
                housing(mesh, o_i, z_i, r, l)
        else:
            flange(mesh, o_i, z_i, robot["flange_radius"])
        if i == 1:
            r, l = robot["housing"][0]
            housing(mesh, add(o_prev, mul(z_prev, robot["housing1_height"])), z_prev, r, l)
    return frames, links


ROBOTS = {
    # housing[i] = (radius, length) of joint i+1's housing
    "ur5": {
        "dh": [("R", 0, PI / 2, 0.089159, 0), ("R", -0.425, 0, 0, 0), ("R", -0.39225, 0, 0, 0),
               ("R", 0, PI / 2, 0.10915, 0), ("R", 0, -PI / 2, 0.09465, 0), ("R", 0, 0, 0.0823, 0)],
        "base_radius": 0.075, "base_height": 0.05, "housing1_height": 0.045,
        "housing": [(0.062, 0.11), (0.062, 0.14), (0.052, 0.12), (0.045, 0.10), (0.045, 0.10), (0.045, 0.10)],
        "link_radius": [0.045, 0.045, 0.038, 0.035, 0.035, 0.032],
        "link_start": [0, 0, 0, 0, 0, 0],
        "flange_radius": 0.04,
    },
    "kr500": {
        "dh": [("R", 0.5, -PI / 2, 1.045, 0), ("R", 1.3, 0, 0, -PI / 2), ("R", 0.055, -PI / 2, 0, 0),
               ("R", 0, PI / 2, 1.025, 0), ("R", 0, -PI / 2, 0, 0), ("R", 0, 0, 0.29, 0)],
        "base_radius": 0.42, "base_height": 0.3, "housing1_height": 0.42,
        "housing": [(0.36, 0.3), (0.26, 0.62), (0.22, 0.5), (0.17, 0.36), (0.15, 0.34), (0.12, 0.2)],
        "link_radius": [0.24, 0.2, 0.16, 0.14, 0.11, 0.09],
        "link_start": [0.3, 0, 0, 0.2, 0, 0],
        "flange_radius": 0.11,
    },
    "scara": {
        "dh": [("R", 0.325, 0, 0.4, 0), ("R", 0.275, PI, 0, 0), ("P", 0, 0, 0, 0), ("R", 0, 0, 0.1, 0)],
        "base_radius": 0.08, "base_height": 0.36, "housing1_height": 0.4,
        "housing": [(0.085, 0.1), (0.07, 0.09), (0.05, 0.16), (0, 0)],
        "link_radius": [0.05, 0.042, 0.018, 0.013],
        "link_start": [0.4, 0, 0, 0],
        "quill": (0.12, 0.1),
        "flange_radius": 0.03,
    },
}

MATERIALS = {  # Kd, sRGB: light housings, mid-grey links, dark caps and flange
    "base": (0.36, 0.38, 0.42),
    "housing": (0.86, 0.87, 0.89),
    "link": (0.72, 0.74, 0.77),
    "cap": (0.25, 0.47, 0.70),
    "quill": (0.55, 0.57, 0.60),
    "flange": (0.30, 0.31, 0.34),
}


def fmt(x):
    s = "%.5f" % x
    return "0.00000" if s == "-0.00000" else s


def write_ply(path, mesh, frame, name):
    """Binary little-endian PLY: assimp reads it in one pass, where its OBJ
    reader fills a 16 MB line cache per file."""
    vertex_index, vertices, faces = {}, [], []
    for material in sorted(mesh.groups):
        rgb = tuple(int(round(255 * c)) for c in MATERIALS[material])
        for tri in mesh.groups[material]:
            face = []
            for p, nrm in tri:
                pk = tuple(float(fmt(c)) for c in inverse_apply(frame, p))
                nk = tuple(float(("%.4f" % c).replace("-0.0000", "0.0000")) for c in unit(inverse_apply(frame, nrm, True)))
                key = (pk, nk, rgb)
                if key not in vertex_index:
                    vertex_index[key] = len(vertices)
                    vertices.append(key)
                face.append(vertex_index[key])
            faces.append(face)
    header = "\n".join([
        "ply", "format binary_little_endian 1.0",
        "comment poecal built-in robot mesh %s (assets/meshes/generate.py), metres, DH frame of this link" % name,
        "element vertex %d" % len(vertices),
        "property float x", "property float y", "property float z",
        "property float nx", "property float ny", "property float nz",
        "property uchar red", "property uchar green", "property uchar blue",
        "element face %d" % len(faces),
        "property list uchar int vertex_indices", "end_header"]) + "\n"
    with open(path, "wb") as f:
        f.write(header.encode("ascii"))
        for pk, nk, rgb in vertices:
            f.write(struct.pack("<6f3B", *pk, *nk, *rgb))
        for face in faces:
            f.write(struct.pack("<B3i", 3, *face))


def main():
    for robot, spec in ROBOTS.items():
        folder = os.path.join(HERE, robot)
        os.makedirs(folder, exist_ok=True)
        frames, links = build(spec)
        for i, mesh in enumerate(links):
            write_ply(os.path.join(folder, "link%d.ply" % i), mesh, frames[i], "%s_link%d" % (robot, i))


if __name__ == "__main__":
    main()
