"""Mutation test of the mesh readers as the command line uses them: seeds of each input format
(ASCII and binary PLY, ASCII and binary STL, OBJ, VTP) written here, then many deterministic
mutations of each (bytes flipped, inserted and deleted, the file cut short, numbers in the text
replaced by extreme ones, count fields of binary headers overwritten), each read by
`developability metrics`. Every run must end with exit status 0 or 1 and a message, within the
time limit: never a signal (a crash in a reader), never a hang.

usage: python3 mutate_mesh_files.py DEVELOPABILITY_EXECUTABLE WORK_DIR [MUTATIONS_PER_SEED]
"""
import os
import random
import re
import struct
import subprocess
import sys

cli = sys.argv[1]
work = sys.argv[2]
per_seed = int(sys.argv[3]) if len(sys.argv) > 3 else 40
os.makedirs(work, exist_ok=True)

# An octahedron: 6 points, 8 triangles.
POINTS = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
FACES = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]


def ply_ascii():
    lines = ["ply", "format ascii 1.0", "element vertex %d" % len(POINTS), "property float x",
             "property float y", "property float z", "element face %d" % len(FACES),
             "property list uchar int vertex_indices", "end_header"]
    lines += ["%g %g %g" % p for p in POINTS] + ["3 %d %d %d" % f for f in FACES]
    return ("\n".join(lines) + "\n").encode()


def ply_binary():
    header = ("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\n"
              "property float y\nproperty float z\nelement face %d\n"
              "property list uchar int vertex_indices\nend_header\n" % (len(POINTS), len(FACES)))
    body = b"".join(struct.pack("<3f", *p) for p in POINTS)
    body += b"".join(struct.pack("<B3i", 3, *f) for f in FACES)
    return header.encode() + body


def stl_ascii():
    lines = ["solid octahedron"]
    for f in FACES:
        lines += ["facet normal 0 0 0", "outer loop"] + ["vertex %g %g %g" % POINTS[i] for i in f]
        lines += ["endloop", "endfacet"]
    return ("\n".join(lines + ["endsolid octahedron"]) + "\n").encode()


def stl_binary():
    data = b"binary octahedron".ljust(80, b" ") + struct.pack("<I", len(FACES))
    for f in FACES:
        data += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *POINTS[i]) for i in f)
        data += struct.pack("<H", 0)
    return data


def obj():
    lines = ["v %g %g %g" % p for p in POINTS] + ["f %d %d %d" % tuple(i + 1 for i in f) for f in FACES]
    return ("\n".join(lines) + "\n").encode()


def vtp():
    points = " ".join("%g %g %g" % p for p in POINTS)
    connectivity = " ".join("%d %d %d" % f for f in FACES)
    offsets = " ".join(str(3 * (k + 1)) for k in range(len(FACES)))
    return ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">\n'
            '<PolyData><Piece NumberOfPoints="%d" NumberOfPolys="%d">\n'
            '<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">%s</DataArray></Points>\n'
            '<Polys><DataArray type="Int64" Name="connectivity" format="ascii">%s</DataArray>\n'
            '<DataArray type="Int64" Name="offsets" format="ascii">%s</DataArray></Polys>\n'
            '</Piece></PolyData></VTKFile>\n' % (len(POINTS), len(FACES), points, connectivity, offsets)).encode()


SEEDS = {"ascii.ply": ply_ascii(), "binary.ply": ply_binary(), "ascii.stl": stl_ascii(),
         "binary.stl": stl_binary(), "mesh.obj": obj(), "mesh.vtp": vtp()}
EXTREMES = [b"0", b"-1", b"255", b"256", b"65535", b"2147483647", b"2147483648", b"-2147483648",
            b"4294967295", b"99999999999999999999", b"1e300", b"nan", b"inf", b"-0"]


def mutate(data, rng):
    data = bytearray(data)
    kind = rng.randrange(6)
    if kind == 0 and data:  # flip bytes
        for _ in range(rng.randint(1, 4)):
            data[rng.randrange(len(data))] = rng.randrange(256)
    elif kind == 1 and data:  # cut short
        del data[rng.randrange(len(data)):]
    elif kind == 2:  # insert random bytes
        at = rng.randrange(len(data) + 1)
        data[at:at] = bytes(rng.randrange(256) for _ in range(rng.randint(1, 16)))
    elif kind == 3 and data:  # delete a run
        at = rng.randrange(len(data))
        del data[at:at + rng.randint(1, 32)]
    elif kind == 4:  # replace a number of the text by an extreme one
        numbers = list(re.finditer(rb"-?\d+(\.\d+)?", bytes(data)))
        if numbers:
            m = rng.choice(numbers)
            data[m.start():m.end()] = rng.choice(EXTREMES)
    else:  # overwrite 4 bytes with an extreme 32-bit count (binary headers, STL's count)
        if len(data) >= 4:
            at = 80 if rng.random() < 0.3 and len(data) >= 84 else rng.randrange(len(data) - 3)
            data[at:at + 4] = struct.pack("<I", rng.choice([0, 1, 0x7FFFFFFF, 0x80000000, 0xFFFFFFFF,
                                                            rng.randrange(1 << 32)]))
    return bytes(data)


failures = []
runs = 0
for name, seed in sorted(SEEDS.items()):
    rng = random.Random(name)
    for k in range(per_seed + 1):
        data = seed if k == 0 else mutate(seed, rng)
        path = os.path.join(work, "%03d-%s" % (k, name))
        with open(path, "wb") as stream:
            stream.write(data)
        try:
            done = subprocess.run([cli, "metrics", path, "-q"], capture_output=True, timeout=60)
        except subprocess.TimeoutExpired:
            failures.append("%s: no answer within 60 s" % path)
            continue
        runs += 1
        if k == 0 and done.returncode != 0:
            failures.append("%s: the seed itself is refused: %s" % (path, done.stderr.decode(errors="replace")[:300]))
        elif done.returncode not in (0, 1):
            failures.append("%s: exit status %d (a crash?): %s"
                            % (path, done.returncode, done.stderr.decode(errors="replace")[-300:]))
        elif done.returncode == 1 and b"developability: " not in done.stderr:
            failures.append("%s: refused without a message" % path)
        else:
            os.remove(path)  # only the failing files stay, to reproduce them
for failure in failures:
    print("FAIL:", failure)
if failures:
    sys.exit(1)
print("%d reads of mutated PLY, STL, OBJ and VTP files, all answered with exit 0 or 1" % runs)
