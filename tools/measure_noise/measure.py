#!/usr/bin/env python3
"""Measures POV-Ray 3.7's solid noise from its renders and writes core/texture/noise_tables.cpp.

What the measurements establish (docs/language.md, "Noise"):
- noise_generator 2 (the default) is value-plus-gradient lattice noise: each integer lattice
  point carries a value v and a gradient g, and noise(p) = sum over the 8 corners c of the cell
  of w(c) (v_c + g_c . (p - c)), with trilinear weights through the cubic s-curve 3t^2 - 2t^3.
- Lattice point (x, y, z) takes one of 256 data entries: entry = S[Z ^ A[Y ^ F[x & 4095]]],
  Y = (y + OY) & 4095, Z = (z + OZ) & 4095, with S (4096 entry numbers), A (a permutation of
  0..4095) and F (4096 numbers) measured here: along z the entry sequence at any (x, y) is one
  sequence xor-shifted, along y at any x another, and x is the innermost index.
- noise_generator 1 is generator 2 on a line (then clipped to [0,1]), fitted here.
- The vector noise of turbulence (DNoise) is the same construction on the same lattice entries,
  with three other data tables (one per component), measured the same way.
Each table is verified against POV-Ray at points far from the measured ones before it is
written. Run from the repository root: tools/measure_noise/measure.py [--json FILE] (about a
minute; --json also writes the tables as JSON for measuring the patterns built on them).
"""
import collections
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pov  # noqa: E402

M = 4095
H = 1e-7  # step of the central differences that read the lattice gradients (the s-curve's
# 3t^2 term biases them by about 1.5 H)
BOZO = '#declare F = function { pattern { bozo } }\n'


def lattice_data(decl, o, d, n, value_fn='F'):
    """Value and central-difference gradient of `value_fn` at lattice points o + i d."""
    out = [pov.precise_grid(o, d, (0, 0, 0), n, 1, value_fn, decl, 0.4, 0.5)[0]]
    for k in range(3):
        e = [0.0, 0.0, 0.0]
        e[k] = H
        dd = decl + '#declare G = function(a,b,c) { (%s(a+%r,b+%r,c+%r)-%s(a-%r,b-%r,c-%r))/%r }\n' % (
            value_fn, e[0], e[1], e[2], value_fn, e[0], e[1], e[2], 2 * H)
        out.append(pov.precise_grid(o, d, (0, 0, 0), n, 1, 'G', dd, 0.2, 0.5)[0])
    return [[out[c][i] for c in range(4)] for i in range(n)]


def cluster_entries(samples):
    """Groups lattice samples (value, gradient) into the distinct data entries."""
    entries, ids = [], []
    for s in samples:
        for k, e in enumerate(entries):
            if all(abs(e[c] - s[c]) < 2e-4 for c in range(4)):
                ids.append(k)
                break
        else:
            entries.append(s)
            ids.append(len(entries) - 1)
    return entries, ids


def xor_offset(s0, s1):
    """The offsets o for which s1[t] = s0[((t + o) ^ d) - o] for some d (mod 4096)."""
    pos = collections.defaultdict(list)
    for p, v in enumerate(s0):
        pos[v].append(p)
    found = []
    for o in range(4096):
        for p in pos[s1[0]]:
            d = ((p + o) & M) ^ o
            if all(s0[((((t + o) & M) ^ d) - o) & M] == s1[t] for t in range(1, 4096)):
                found.append(o)
                break
    return found


def common_offset(starts, d):
    """The smallest offset that xor-relates the lines from `starts` along d to the first."""
    lines = [[round(v * 65535) for v in pov.grid(o, d, (0, 0, 0), 4096, 1, 'F', BOZO)[0]] for o in starts]
    found = set(range(4096))
    for line in lines[1:]:
        found &= set(xor_offset(lines[0], line))
    if not found:
        raise SystemExit('no offset xor-relates the lattice lines')
    return min(found)


def main():
    # 1. The z line x = y = 0: every entry appears 16 times in its period of 4096.
    zline = lattice_data(BOZO, (0, 0, 0), (0, 0, 1), 4096)
    entries, zid = cluster_entries(zline)
    if len(entries) != 256:
        raise SystemExit('expected 256 lattice entries, found %d' % len(entries))
    data = [[sum(zline[i][c] for i in range(4096) if zid[i] == k) / zid.count(k) for c in range(4)]
            for k in range(256)]
    print('lattice entries: 256, each %s times per z period' % sorted(set(zid.count(k) for k in range(256))))
    q16 = [round(d[0] * 65535) for d in data]

    def ids_of(v):
        q = round(v * 65535)
        return {k for k in range(256) if abs(q16[k] - q) <= 1}

    # 2. The z offset: z lines at y = 0 and y = 1 are one sequence xor-shifted.
    oz = common_offset([(0, y, 0) for y in range(4)], (0, 0, 1))
    S = [0] * 4096
    for z in range(4096):
        S[(z + oz) & M] = zid[z]
    pos = collections.defaultdict(list)
    for Z, k in enumerate(S):
        pos[k].append(Z)

    def xor_of(values):  # values at z = 0..7 of one (x, y): the e with S[Z ^ e] matching
        c = {Z ^ ((0 + oz) & M) for k in ids_of(values[0]) for Z in pos[k]}
        c = [e for e in c if all(S[((z + oz) & M) ^ e] in ids_of(values[z]) for z in range(8))]
        if len(c) != 1:
            raise SystemExit('lattice hash: %d candidates' % len(c))
        return c[0]

    # 3. e(x, y) for x = 0 and every y, and for y = 0, 1, 2 and every x.
    def xors(o, d):
        g = pov.grid(o, d, (0, 0, 1), 4096, 8, 'F', BOZO)
        return [xor_of([g[z][i] for z in range(8)]) for i in range(4096)]
    ey = xors((0, 0, 0), (0, 1, 0))
    ex = [xors((0, y, 0), (1, 0, 0)) for y in range(3)]
    # The y offset, as the z one: y lines at x = 0 and x = 1 are one sequence xor-shifted.
    oy = common_offset([(x, 0, 0) for x in range(4)], (0, 1, 0))
    A = [0] * 4096
    for y in range(4096):
        A[(y + oy) & M] = ey[y]
    inv = {a: Y for Y, a in enumerate(A)}
    if len(inv) != 4096:
        raise SystemExit('A is not a permutation')
    F = [inv[ex[0][x]] ^ (oy & M) for x in range(4096)]
    if not all(A[((y + oy) & M) ^ F[x]] == ex[y][x] for y in range(3) for x in range(4096)):
        raise SystemExit('the x hash does not fit')
    print('offsets: y %d, z %d' % (oy, oz))

    def entry(x, y, z):
        return S[((z + oz) & M) ^ A[((y + oy) & M) ^ F[x & M]]]

    # 4. The vector noise: per component, value and gradient at the z-line lattice points
    # (the x and y components) and the x line (z), grouped by entry.
    dn = []
    for k, ax in enumerate('xyz'):
        decl = ('#declare T = function { pattern { function { 0.5 + 0.2*%s } '
                'warp { turbulence <1,1,1> octaves 1 } } }\n'
                '#declare D = function(a,b,c) { (T(a,b,c)-0.5)/0.2 - %s }\n') % (ax, 'abc'[k])
        d = (0, 0, 1) if ax != 'z' else (1, 0, 0)
        samples = lattice_data(decl, (0, 0, 0), d, 4096, 'D')
        groups = collections.defaultdict(list)
        for i in range(4096):
            groups[entry(*[i * d[t] for t in range(3)])].append(samples[i])
        dn.append([[sum(s[c] for s in groups[e]) / len(groups[e]) for c in range(4)] for e in range(256)])

    if '--json' in sys.argv:  # the tables for further measuring (patterns built on the noise)
        import json
        with open(sys.argv[sys.argv.index('--json') + 1], 'w') as f:
            json.dump({'S': S, 'A': A, 'F': F, 'oy': oy, 'oz': oz, 'data': data, 'dn': dn}, f)
    verify(entry, data, dn)
    write_tables(S, A, F, oy, oz, data, dn, generator1_line())


def interp(tab, entry, p):
    i = [math.floor(t) for t in p]
    f = [p[k] - i[k] for k in range(3)]
    s = [t * t * (3 - 2 * t) for t in f]
    tot = 0.0
    for c in range(8):
        d = [(c >> k) & 1 for k in range(3)]
        w = 1.0
        for k in range(3):
            w *= s[k] if d[k] else 1 - s[k]
        e = tab[entry(i[0] + d[0], i[1] + d[1], i[2] + d[2])]
        tot += w * (e[0] + sum(e[1 + k] * (f[k] - d[k]) for k in range(3)))
    return tot


def verify(entry, data, dn):
    """Noise and vector noise at points far from those measured, against POV-Ray."""
    o, dx, dy = (-3011.3, 1234.71, 20001.37), (0.311, 0.0123, 0.097), (0.0171, 0.283, 0.0519)
    g = pov.grid(o, dx, dy, 128, 64, 'F', BOZO)
    worst = max(abs(interp(data, entry, [o[k] + i * dx[k] + j * dy[k] for k in range(3)]) - g[j][i])
                for j in range(64) for i in range(128))
    print('noise: largest difference from POV-Ray %.2g (16-bit output step 1.5e-5)' % worst)
    if worst > 3e-5:
        raise SystemExit('noise model does not match')
    for k, ax in enumerate('xyz'):
        decl = ('#declare T = function { pattern { function { 0.5 + 0.2*%s } '
                'warp { turbulence <1,1,1> octaves 1 } } }\n'
                '#declare D = function(a,b,c) { (T(a,b,c)-0.5)/0.2 - %s }\n') % (ax, 'abc'[k])
        o = [(-0.3, 0.1, 0.37)[t] + (-517, 1029, -2001)[t] * (t != k) for t in range(3)]
        # the measured coordinate stays near 0, inside the function's range
        ex = [dx[t] if t != k else 0.003 for t in range(3)]
        ey = [dy[t] if t != k else 0.005 for t in range(3)]
        g = pov.grid(o, ex, ey, 64, 64, 'D', decl, 0.25, 0.5)
        worst = max(abs(interp(dn[k], entry, [o[t] + i * ex[t] + j * ey[t] for t in range(3)]) - g[j][i])
                    for j in range(64) for i in range(64))
        print('vector noise %s: largest difference %.2g (output step 6e-5)' % (ax, worst))
        if worst > 1e-4:
            raise SystemExit('vector noise model does not match')


def generator1_line():
    """noise_generator 1 against 2 at the same points (where 1 is not clipped): a line."""
    o, dx, dy = (0.37, 0.21, 0.13), (0.0311, 0.0173, 0.0071), (0.0213, 0.0457, 0.0519)
    g = [pov.precise_grid(o, dx, dy, 64, 16, 'F', '#declare F = function { pattern { bozo noise_generator %d } }\n' % n)
         for n in (1, 2)]
    pts = [(g[1][j][i], g[0][j][i]) for j in range(16) for i in range(64) if 0.001 < g[0][j][i] < 0.999]
    n = len(pts)
    sx, sy = sum(a for a, _ in pts), sum(b for _, b in pts)
    sxx, sxy = sum(a * a for a, _ in pts), sum(a * b for a, b in pts)
    gain = (n * sxy - sx * sy) / (n * sxx - sx * sx)
    offset = (sy - gain * sx) / n
    worst = max(abs(gain * a + offset - b) for a, b in pts)
    print('generator 1 = %.8f * generator 2 %+.8f, largest residual %.2g' % (gain, offset, worst))
    if worst > 1e-6:
        raise SystemExit('generator 1 is not a line of generator 2')
    return gain, offset


def fmt_ints(v, per=16):
    return ',\n'.join('    ' + ', '.join('%d' % t for t in v[i:i + per]) for i in range(0, len(v), per))


def fmt_entries(tab):
    return ',\n'.join('    {%s}' % ', '.join('%.8f' % t for t in e) for e in tab)


def write_tables(S, A, F, oy, oz, data, dn, gen1):
    path = os.path.join('core', 'texture', 'noise_tables.cpp')
    with open(path, 'w') as f:
        f.write('// Generated by tools/measure_noise/measure.py from POV-Ray 3.7 renders; do not edit.\n'
                '// The lattice hash and data of POV-Ray\'s noise (see core/texture/noise_tables.h).\n'
                '#include "core/texture/noise_tables.h"\n\nnamespace pss::noise::tables {\n\n')
        f.write('const int kOffsetY = %d;\nconst int kOffsetZ = %d;\n\n' % (oy, oz))
        f.write('const double kGenerator1Gain = %.8f;\nconst double kGenerator1Offset = %.8f;\n\n' % gen1)
        for name, v in (('kHashX', F), ('kHashY', A), ('kEntryZ', S)):
            f.write('const uint16_t %s[4096] = {\n%s};\n\n' % (name, fmt_ints(v)))
        f.write('const Entry kNoise[256] = {\n%s};\n\n' % fmt_entries(data))
        f.write('const Entry kVectorNoise[3][256] = {\n')
        f.write(',\n'.join('  {\n%s}' % fmt_entries(t) for t in dn))
        f.write('};\n\n}  // namespace pss::noise::tables\n')
    print('wrote', path)


if __name__ == '__main__':
    main()
