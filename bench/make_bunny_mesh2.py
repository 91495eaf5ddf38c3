#!/usr/bin/env python3
"""Write the bunny mesh (a binary little-endian PLY with float x y z vertices and uchar/int
vertex_indices faces) as a POV-Ray mesh2 with per-vertex normals (area-weighted face normals),
declared as `Bunny`, a solid for CSG (inside_vector), for bench/compare.sh's POV-Ray side.

usage: make_bunny_mesh2.py [--flat] bunny_mesh.ply out.inc
  --flat: no normal_vectors (flat triangles), as tests/reference/scenes/54_mesh_bunny.pov uses
"""
import math
import struct
import sys

SIZES = {"char": "b", "uchar": "B", "short": "h", "ushort": "H", "int": "i", "uint": "I",
         "float": "f", "double": "d", "int8": "b", "uint8": "B", "int32": "i", "uint32": "I",
         "float32": "f", "float64": "d"}


def read_header(f):
    elements, cur = [], None
    if f.readline().strip() != b"ply":
        sys.exit("not a PLY file")
    while True:
        words = f.readline().decode().split()
        if not words:
            continue
        if words[0] == "format" and words[1] != "binary_little_endian":
            sys.exit("only binary little-endian PLY is handled")
        if words[0] == "element":
            cur = {"name": words[1], "count": int(words[2]), "props": []}
            elements.append(cur)
        if words[0] == "property":
            cur["props"].append(words[1:])
        if words[0] == "end_header":
            return elements


def read_ply(path):
    with open(path, "rb") as f:
        elements = read_header(f)
        verts, faces = [], []
        for el in elements:
            for _ in range(el["count"]):
                row = []
                for p in el["props"]:
                    if p[0] == "list":
                        n = struct.unpack("<" + SIZES[p[1]], f.read(struct.calcsize(SIZES[p[1]])))[0]
                        fmt = "<%d%s" % (n, SIZES[p[2]])
                        row.append(struct.unpack(fmt, f.read(struct.calcsize(fmt))))
                    else:
                        fmt = "<" + SIZES[p[0]]
                        row.append(struct.unpack(fmt, f.read(struct.calcsize(fmt)))[0])
                if el["name"] == "vertex":
                    verts.append(row[:3])
                elif el["name"] == "face":
                    idx = row[0]
                    for k in range(1, len(idx) - 1):  # fan-triangulate polygons
                        faces.append((idx[0], idx[k], idx[k + 1]))
        return verts, faces


def vertex_normals(verts, faces):
    normals = [[0.0, 0.0, 0.0] for _ in verts]
    for a, b, c in faces:
        pa, pb, pc = verts[a], verts[b], verts[c]
        u = [pb[i] - pa[i] for i in range(3)]
        v = [pc[i] - pa[i] for i in range(3)]
        n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
        for i in (a, b, c):
            for k in range(3):
                normals[i][k] += n[k]
    out = []
    for n in normals:
        length = math.sqrt(sum(x * x for x in n)) or 1.0
        out.append([x / length for x in n])
    return out


def main(src, dst, flat=False):
    verts, faces = read_ply(src)
    normals = [] if flat else vertex_normals(verts, faces)
    vec = lambda p: "<%.7g,%.7g,%.7g>" % tuple(p)
    with open(dst, "w") as o:
        o.write("// %s: %d vertices, %d triangles (bench/make_bunny_mesh2.py)\n" % (src, len(verts), len(faces)))
        o.write("#declare Bunny = mesh2 {\n  vertex_vectors { %d,\n" % len(verts))
        o.write(",\n".join(vec(p) for p in verts))
        if normals:
            o.write("\n  }\n  normal_vectors { %d,\n" % len(normals))
            o.write(",\n".join(vec(n) for n in normals))
        o.write("\n  }\n  face_indices { %d,\n" % len(faces))
        o.write(",\n".join("<%d,%d,%d>" % f for f in faces))
        o.write("\n  }\n  inside_vector <0, 0, 1>\n}\n")


if __name__ == "__main__":
    args = sys.argv[1:]
    flat = args[:1] == ["--flat"]
    if flat:
        args = args[1:]
    if len(args) != 2:
        sys.exit(__doc__)
    main(args[0], args[1], flat)
