#!/usr/bin/env python3
"""Reads crackle's feature points back from POV-Ray 3.7 renders (docs/language.md, 5.7.2).

`crackle form <0.5, 0, 0> metric 2` on an ambient-only plane z = Z0, seen by an orthographic
camera and written as linear 16-bit grey PPM, gives d/2, d the distance to the nearest feature
point. Inside one Voronoi cell d^2 - x^2 - y^2 is linear in (x, y):
    d^2 - x^2 - y^2 = -2 px x - 2 py y + (px^2 + py^2 + (Z0 - pz)^2),
so a least-squares fit over the cell's pixels gives px, py and |Z0 - pz| (to about 1e-6); a second
plane settles the sign of Z0 - pz.

Usage (from anywhere, POV-Ray 3.7 installed):
  measure.py point X Y Z0 Z1   the point nearest to (X, Y) on the planes Z0 and Z1, e.g.
                               `measure.py point 0.71 0.44 0.2 0.36` -> 0.711819 0.436657 0.356399
  measure.py cells X0 Y0 Z0    rough positions of the points seen over [X0, X0+4] x [Y0, Y0+4]
Standard library only.
"""
import math
import os
import subprocess
import sys
import tempfile


def render(z0, x0, y0, size, res):
    """Pattern values (0..1) of the plane z = z0 over [x0, x0+size] x [y0, y0+size], rows from the top."""
    body = "crackle form <0.5, 0, 0> metric 2 color_map { [0 rgb 0] [1 rgb 1] }"
    scene = (f"camera {{ orthographic location <{x0 + size / 2}, {y0 + size / 2}, {z0 - 1}> direction z "
             f"right {size}*x up {size}*y }}\n"
             f"plane {{ z, {z0} texture {{ pigment {{ {body} }} finish {{ ambient 1 diffuse 0 }} }} }}\n")
    with tempfile.TemporaryDirectory() as tmp:
        pov, out = os.path.join(tmp, "c.pov"), os.path.join(tmp, "c.ppm")
        with open(pov, "w") as f:
            f.write(scene)
        subprocess.run(["povray", "-D", "-V", "+FP16", f"+W{res}", f"+H{res}", "-A", "+WT1", f"+I{pov}",
                        f"+O{out}", "Grayscale_Output=on"], capture_output=True, check=True)
        with open(out, "rb") as f:
            data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:  # P5 width height maxval, with comment lines
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        fields.append(data[start:pos])
    pos += 1
    w, h, top = int(fields[1]), int(fields[2]), int(fields[3])
    return [[(data[pos + 2 * (j * w + i)] << 8 | data[pos + 2 * (j * w + i) + 1]) / top for i in range(w)]
            for j in range(h)]


def solve3(a, b):
    def det(m):
        return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
    d = det(a)
    out = []
    for c in range(3):
        m = [row[:] for row in a]
        for r in range(3):
            m[r][c] = b[r]
        out.append(det(m) / d)
    return out


def fit(z0, cx, cy, half=0.15, res=120):
    """px, py, |z0 - pz| of the point whose cell holds the square around (cx, cy)."""
    img = render(z0, cx - half, cy - half, 2 * half, res)
    h = 2 * half / res
    pts = []
    for j in range(res):
        for i in range(res):
            d = 2 * img[j][i]
            if d < 1.99:  # not clipped at the map's end
                pts.append((i * h + h / 2 - half, half - (j * h + h / 2), d * d))
    for _ in range(3):  # refit on the pixels of the dominant cell
        a = [[0.0] * 3 for _ in range(3)]
        b = [0.0] * 3
        for x, y, d2 in pts:
            f = (x, y, 1.0)
            t = d2 - x * x - y * y
            for r in range(3):
                b[r] += f[r] * t
                for c in range(3):
                    a[r][c] += f[r] * f[c]
        a1, a2, a3 = solve3(a, b)
        px, py = -a1 / 2, -a2 / 2
        dz2 = a3 - px * px - py * py
        pts = [(x, y, d2) for x, y, d2 in pts if abs(d2 - (x - px) ** 2 - (y - py) ** 2 - dz2) < 3e-4]
    return cx + px, cy + py, math.sqrt(max(dz2, 0.0))


def point(x, y, z0, z1):
    px, py, d0 = fit(z0, x, y)
    _, _, d1 = fit(z1, px, py)
    candidates = [z0 - d0, z0 + d0]
    pz = min(candidates, key=lambda z: abs(abs(z1 - z) - d1))
    return px, py, pz


def cells(x0, y0, z0, res=400):
    """Rough point positions (gradient of d^2 per pixel, grouped) over a 4 x 4 square."""
    size = 4
    img = render(z0, x0, y0, size, res)
    h = size / res
    d2 = [[(2 * v) ** 2 for v in row] for row in img]
    groups = {}
    for j in range(1, res - 1):
        for i in range(1, res - 1):
            c = d2[j][i]
            if abs(d2[j][i + 1] + d2[j][i - 1] - 2 * c - 2 * h * h) > 2e-5 or c > 3.99:
                continue
            x, y = x0 + (i + 0.5) * h, y0 + size - (j + 0.5) * h
            px = x - (d2[j][i + 1] - d2[j][i - 1]) / (4 * h)
            py = y + (d2[j + 1][i] - d2[j - 1][i]) / (4 * h)
            groups.setdefault((round(px, 1), round(py, 1)), []).append((px, py))
    for g in sorted(groups.values(), key=len, reverse=True):
        if len(g) > 200:
            print("%.4f %.4f  (%d pixels)" % (sum(p[0] for p in g) / len(g), sum(p[1] for p in g) / len(g), len(g)))


def main(argv):
    if len(argv) == 6 and argv[1] == "point":
        print("%.6f %.6f %.6f" % point(*map(float, argv[2:6])))
    elif len(argv) == 5 and argv[1] == "cells":
        cells(*map(float, argv[2:5]))
    else:
        sys.stderr.write(__doc__)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
