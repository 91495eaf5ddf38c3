#!/usr/bin/env python3
"""Convert an ASCII PLY point cloud (x y z [nx ny nz] per vertex) to binary little-endian PLY
with float properties. Faces and other elements are not carried over.

usage: convert_ply.py in.ply out.ply
"""
import struct
import sys


def main(src, dst):
    with open(src, "r") as f:
        lines = f.read().split("\n")
    if lines[0].strip() != "ply" or "format ascii" not in lines[1]:
        sys.exit(f"{src}: not an ASCII PLY file")
    props, count, end = [], None, None
    in_vertex = False
    for i, line in enumerate(lines):
        words = line.split()
        if not words:
            continue
        if words[0] == "element":
            in_vertex = words[1] == "vertex"
            if in_vertex:
                count = int(words[2])
        elif words[0] == "property" and in_vertex:
            props.append(words[-1])
        elif words[0] == "end_header":
            end = i + 1
            break
    wanted = [p for p in ("x", "y", "z", "nx", "ny", "nz") if p in props]
    cols = [props.index(p) for p in wanted]
    body = [l.split() for l in lines[end:] if l.strip()]
    if len(body) < count:
        sys.exit(f"{src}: header declares {count} vertices, file has {len(body)}")
    out = bytearray()
    pack = struct.Struct("<" + "f" * len(wanted)).pack
    for words in body[:count]:
        out += pack(*(float(words[c]) for c in cols))
    header = "ply\nformat binary_little_endian 1.0\n"
    header += "comment converted by tools/convert_ply.py\n"
    header += f"element vertex {count}\n"
    header += "".join(f"property float {p}\n" for p in wanted)
    header += "end_header\n"
    with open(dst, "wb") as f:
        f.write(header.encode("ascii"))
        f.write(out)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
