#!/usr/bin/env python3
"""Writes the bad-input corpus as .obj files (Python 3 standard library only).

usage: generate_bad_inputs.py SOURCE_DIR OUTPUT_DIR

Every case is small and generated here, never committed; the scaled cases are
Data/bumpy_icosphere.obj with its coordinates (in single precision) multiplied by 2^20 and 2^-20. CASES lists the
file names (without the extension: .obj, .ply for nan_coordinates_ply) in a fixed order, with
a one-line description each.
"""

import math
import os
import struct
import random
import sys

CASES = {
    "empty": "empty file (0 bytes)",
    "random_bytes": "4 KiB of random bytes (seeded)",
    "out_of_range_index": "a face referencing vertex 7 of 4",
    "nan_coordinates": "an octahedron with one NaN coordinate",
    "nan_coordinates_ply": "the same as an ASCII .ply file (the OBJ reader reads nan as 0)",
    "non_manifold_edge": "three triangles on one edge (a fin)",
    "bow_tie": "two triangles sharing only a vertex",
    "mobius_strip": "a Moebius strip of 12 triangles (non-orientable)",
    "degenerate_faces": "an octahedron plus a collinear (zero-area) and a repeated-vertex face",
    "duplicate_faces": "an octahedron with one face listed twice",
    "doubled_triangle": "a triangle and its reverse (a closed two-triangle pillow)",
    "isolated_vertices": "an octahedron plus three vertices no face uses",
    "single_triangle": "one triangle",
    "scaled_1e6": "Data/bumpy_icosphere.obj times 2^20 (about 1e6)",
    "scaled_1e-6": "Data/bumpy_icosphere.obj times 2^-20 (about 1e-6)",
    "unscaled": "Data/bumpy_icosphere.obj (the reference of the scaled cases)",
    "quads": "a cube of 6 x 2 x 2 quads",
    "mixed_polygons": "a closed surface of triangles, quads and pentagons (a pentagonal prism)",
}

OCTAHEDRON_VERTICES = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
# Counter-clockwise seen from outside, 1-based.
OCTAHEDRON_FACES = [(1, 3, 5), (3, 2, 5), (2, 4, 5), (4, 1, 5),
                    (3, 1, 6), (2, 3, 6), (4, 2, 6), (1, 4, 6)]


def obj_text(vertices, faces, comment):
    lines = ["# " + comment]
    lines += ["v %r %r %r" % tuple(float(c) for c in v) for v in vertices]
    lines += ["f " + " ".join(str(i) for i in f) for f in faces]
    return "\n".join(lines) + "\n"


def ply_text(vertices, faces, comment):
    """ASCII PLY with float coordinates written as Python's repr (nan stays nan); 1-based faces."""
    lines = ["ply", "format ascii 1.0", "comment " + comment,
             "element vertex %d" % len(vertices)] + ["property float %s" % c for c in "xyz"]
    lines += ["element face %d" % len(faces), "property list uchar int vertex_indices",
              "end_header"]
    lines += ["%r %r %r" % tuple(float(c) for c in v) for v in vertices]
    lines += [" ".join(str(i) for i in [len(f)] + [i - 1 for i in f]) for f in faces]
    return "\n".join(lines) + "\n"


def mobius_strip(n=6, width=0.3):
    vertices = []
    for i in range(n):
        t = 2 * math.pi * i / n
        for w in (-width, width):
            r = 1 + w * math.cos(t / 2)
            vertices.append((r * math.cos(t), r * math.sin(t), w * math.sin(t / 2)))
    faces = []
    for i in range(n):
        a, b = 2 * i + 1, 2 * i + 2
        c, d = (2 * i + 3, 2 * i + 4) if i < n - 1 else (2, 1)  # the half twist
        faces += [(a, c, b), (b, c, d)]
    return vertices, faces


def quad_cube(n=2):
    """The surface of [-1, 1]^3 with an n x n grid of quads on each side, outward."""
    index = {}
    vertices = []

    def vertex(p):
        key = tuple(round(c, 9) for c in p)
        if key not in index:
            vertices.append(p)
            index[key] = len(vertices)
        return index[key]

    faces = []
    for axis in range(3):
        for sign in (-1, 1):
            u_axis, v_axis = (axis + 1) % 3, (axis + 2) % 3
            for i in range(n):
                for j in range(n):
                    corners = []
                    for du, dv in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        p = [0.0, 0.0, 0.0]
                        p[axis] = float(sign)
                        p[u_axis] = -1 + 2 * (i + du) / n
                        p[v_axis] = -1 + 2 * (j + dv) / n
                        corners.append(vertex(tuple(p)))
                    # (u, v, axis) is right-handed: counter-clockwise seen from +axis.
                    faces.append(tuple(corners) if sign > 0 else tuple(reversed(corners)))
    return vertices, faces


def pentagonal_prism():
    """Two pentagons, five side faces: three quads and two split into triangles."""
    vertices = []
    for z in (-0.5, 0.5):
        for k in range(5):
            t = 2 * math.pi * k / 5
            vertices.append((math.cos(t), math.sin(t), z))
    bottom = tuple(range(5, 0, -1))  # 1..5 at z = -0.5, seen from below
    top = tuple(range(6, 11))
    faces = [bottom, top]
    for k in range(5):
        a, b = k + 1, (k + 1) % 5 + 1
        c, d = b + 5, a + 5
        if k < 3:
            faces.append((a, b, c, d))
        else:
            faces += [(a, b, c), (a, c, d)]
    return vertices, faces


def read_obj_vertices_faces(path):
    vertices, faces = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                vertices.append(tuple(float(c) for c in parts[1:4]))
            elif parts[0] == "f":
                faces.append(tuple(int(p.split("/")[0]) for p in parts[1:]))
    return vertices, faces


def write_corpus(source_dir, output_dir):
    """Writes every case of CASES to OUTPUT_DIR/<case>.obj (.ply); returns the paths by case."""
    os.makedirs(output_dir, exist_ok=True)
    octahedron = OCTAHEDRON_VERTICES
    texts = {}
    texts["out_of_range_index"] = obj_text(
        [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)], [(1, 2, 3), (2, 4, 7)],
        CASES["out_of_range_index"])
    nan_vertices = list(octahedron)
    nan_vertices[2] = (0.0, float("nan"), 0.0)
    texts["nan_coordinates"] = obj_text(nan_vertices, OCTAHEDRON_FACES, CASES["nan_coordinates"])
    texts["nan_coordinates_ply"] = ply_text(nan_vertices, OCTAHEDRON_FACES,
                                            CASES["nan_coordinates_ply"])
    texts["non_manifold_edge"] = obj_text(
        [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1)], [(1, 2, 3), (2, 1, 4), (1, 2, 5)],
        CASES["non_manifold_edge"])
    texts["bow_tie"] = obj_text(
        [(0, 0, 0), (1, 1, 0), (1, -1, 0), (-1, 1, 0), (-1, -1, 0)], [(1, 3, 2), (1, 4, 5)],
        CASES["bow_tie"])
    texts["mobius_strip"] = obj_text(*mobius_strip(), CASES["mobius_strip"])
    texts["degenerate_faces"] = obj_text(
        octahedron + [(0.5, 0, 0), (2, 0, 0)],
        OCTAHEDRON_FACES + [(1, 7, 8), (3, 3, 5)], CASES["degenerate_faces"])
    texts["duplicate_faces"] = obj_text(
        octahedron, OCTAHEDRON_FACES + [OCTAHEDRON_FACES[0]], CASES["duplicate_faces"])
    texts["doubled_triangle"] = obj_text(
        [(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(1, 2, 3), (1, 3, 2)], CASES["doubled_triangle"])
    texts["isolated_vertices"] = obj_text(
        octahedron + [(3, 3, 3), (-3, 2, 1), (0, 0, 4)], OCTAHEDRON_FACES,
        CASES["isolated_vertices"])
    texts["single_triangle"] = obj_text(
        [(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(1, 2, 3)], CASES["single_triangle"])
    bumpy_vertices, bumpy_faces = read_obj_vertices_faces(
        os.path.join(source_dir, "Data", "bumpy_icosphere.obj"))
    # Coordinates rounded to single precision and scaled by powers of two (2^±20, about 1e±6):
    # every reader, single precision (VTK 9.1's OBJ reader) or double, then reads exactly the
    # scaled unscaled mesh, so that the flows must agree to rounding.
    to_float = lambda c: struct.unpack("f", struct.pack("f", c))[0]
    for name, scale in (("unscaled", 1.0), ("scaled_1e6", 2.0 ** 20), ("scaled_1e-6", 2.0 ** -20)):
        texts[name] = obj_text([tuple(scale * to_float(c) for c in v) for v in bumpy_vertices],
                               bumpy_faces, CASES[name])
    texts["quads"] = obj_text(*quad_cube(), CASES["quads"])
    texts["mixed_polygons"] = obj_text(*pentagonal_prism(), CASES["mixed_polygons"])

    paths = {}
    for name in CASES:
        path = os.path.join(output_dir, name + (".ply" if name.endswith("_ply") else ".obj"))
        if name == "empty":
            data = b""
        elif name == "random_bytes":
            data = random.Random(9).randbytes(4096)
        else:
            data = texts[name].encode()
        with open(path, "wb") as f:
            f.write(data)
        paths[name] = path
    return paths


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: generate_bad_inputs.py SOURCE_DIR OUTPUT_DIR")
    for case, path in write_corpus(sys.argv[1], sys.argv[2]).items():
        print("%-20s %s" % (case, path))
