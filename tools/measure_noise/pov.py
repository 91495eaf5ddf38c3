"""Reading pattern values back from POV-Ray 3.7 renders (the oracle of tools/measure_noise).

A render is an orthographic view of an ambient-only plane whose pigment is a function of the
pixel: pixel (i, j) (j counted from the bottom row) sees the plane point x = i + 0.5,
y = j + 0.5, so floor(x) and floor(y) are the pixel's indices, and the pigment's function maps
them to any sample point. Output is linear 16-bit PPM (File_Gamma 1, assumed_gamma 1), so a
value in [0, 1] comes back to 1/131070.
"""
import os
import struct
import subprocess
import tempfile

HEADER = '#version 3.7;\nglobal_settings { assumed_gamma 1 }\n'


def read_ppm16(path):
    data = open(path, 'rb').read()
    tokens, i = [], 0
    while len(tokens) < 4:
        while data[i:i + 1].isspace():
            i += 1
        if data[i:i + 1] == b'#':
            while data[i:i + 1] != b'\n':
                i += 1
            continue
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        tokens.append(data[i:j])
        i = j
    i += 1
    w, h, maxval = int(tokens[1]), int(tokens[2]), int(tokens[3])
    if maxval != 65535:
        raise RuntimeError('expected a 16-bit PPM, got maxval %d' % maxval)
    n = w * h * 3
    return w, h, struct.unpack('>%dH' % n, data[i:i + 2 * n])


def render(expr, w, h, decl=''):
    """Values of the function expression `expr` of (x, y) at the pixels: result[j][i]."""
    d = tempfile.mkdtemp(prefix='measure_noise_')
    try:
        scene = HEADER + decl + (
            'camera { orthographic location <%d/2, %d/2, -1> direction z right %d*x up %d*y }\n'
            'plane { z, 0 pigment { function { %s } color_map { [0 rgb 0] [1 rgb 1] } }\n'
            '  finish { ambient 1 diffuse 0 } }\n') % (w, h, w, h, expr)
        with open(os.path.join(d, 's.pov'), 'w') as f:
            f.write(scene)
        r = subprocess.run(['povray', '-D', '-V', '+FP16', '+W%d' % w, '+H%d' % h, '-A', '+WT1',
                            'File_Gamma=1.0', '+I' + os.path.join(d, 's.pov'),
                            '+O' + os.path.join(d, 'o.ppm')], capture_output=True, text=True)
        if r.returncode:
            raise RuntimeError('povray failed:\n' + r.stderr[-2000:])
        W, H, v = read_ppm16(os.path.join(d, 'o.ppm'))
    finally:
        subprocess.run(['rm', '-rf', d])
    return [[v[3 * ((H - 1 - j) * W + i)] / 65535.0 for i in range(W)] for j in range(H)]


def point_args(o, dx, dy):
    return ','.join('(%r + floor(x)*%r + floor(y)*%r)' % (o[k], dx[k], dy[k]) for k in range(3))


def grid(o, dx, dy, nx, ny, fn, decl, scale=1.0, bias=0.0):
    """fn(o + i dx + j dy) for i < nx, j < ny, written as fn * scale + bias: result[j][i]."""
    expr = '%s(%s)*%r+%r' % (fn, point_args(o, dx, dy), scale, bias)
    return [[(v - bias) / scale for v in row] for row in render(expr, nx, ny, decl)]


def precise_grid(o, dx, dy, nx, ny, fn, decl, scale=1.0, bias=0.0):
    """As grid, to about 1/(131070*256) of the written range: a second render gives the
    fraction of 256 * (written value), and the coarse value picks its integer part."""
    coarse = grid(o, dx, dy, nx, ny, fn, decl, scale, bias)
    expr = 'mod(256*(%s(%s)*%r+%r), 1)' % (fn, point_args(o, dx, dy), scale, bias)
    fine = render(expr, nx, ny, decl)
    out = []
    for crow, frow in zip(coarse, fine):
        row = []
        for c, f in zip(crow, frow):
            w = c * scale + bias
            n = round(w * 256 - f)
            row.append(((n + f) / 256 - bias) / scale)
        out.append(row)
    return out
