#!/usr/bin/env python3
"""Measures POV-Ray 3.7's noise_generator 3 from its renders; writes core/texture/noise_gen3_tables.cpp.

What the measurements establish (docs/language.md, "Noise"):
- Generator 3 is gradient noise with the cubic s-curve 3t^2 - 2t^3 (a fit of one cell's 1536
  samples leaves 3e-8 with the cubic, 3e-2 with Perlin's 2002 quintic), so it is not Perlin's
  improved noise: noise(p) = V + sum over the 8 corners c of w(c) g_c . (p - c), trilinear
  weights through the s-curve, V the value at every lattice point (a constant).
- Its lattice is shifted: lattice points sit at integers minus C on every axis (C measured as
  the point where all lattice values meet).
- The gradient of lattice point (x, y, z) is G[(P[(P[x & M] + y) & M] + z) & M], M = 2047,
  P a table of 2048 numbers (one value twice, one missing: not a permutation) and G 2048
  gradients, all of one length (0.795): along z the gradients repeat every 2048, along y and x
  the z sequence is the same one shifted, and one table P explains both shifts.
- Over 90000 points (function { pattern { bozo } } written as 0.4 v + 0.1) its values stay inside
  [0, 0.992], so whether POV-Ray clips them at 0 and 1 is not seen; pssray clips, as for 1 and 2.
Each table is verified against POV-Ray at points far from the measured ones (negative and
large coordinates) before it is written. Run from the repository root (about a minute).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pov  # noqa: E402

M = 2047
N = 2048
H = 1e-6  # step of the central differences that read the lattice gradients
NOISE3 = '#declare F = function { pattern { bozo noise_generator 3 } }\n'


def solve(rows, v):
    """Least squares by the normal equations (a handful of unknowns); coefficients, worst residual."""
    n = len(rows[0])
    a = [[sum(r[i] * r[j] for r in rows) for j in range(n)] + [sum(r[i] * y for r, y in zip(rows, v))]
         for i in range(n)]
    for i in range(n):
        p = max(range(i, n), key=lambda k: abs(a[k][i]))
        a[i], a[p] = a[p], a[i]
        for k in range(n):
            if k != i:
                f = a[k][i] / a[i][i]
                a[k] = [x - f * y for x, y in zip(a[k], a[i])]
    c = [a[i][n] / a[i][i] for i in range(n)]
    return c, max(abs(sum(ci * ri for ci, ri in zip(c, r)) - y) for r, y in zip(rows, v))


def lattice_shift():
    """C and V: values at the points (i, j, 0) - C (1 + 1 + 1) for two trial C lie on lines
    through one common value V at the true C."""
    trial = (-0.0233, -0.0230)
    g = [sum(pov.precise_grid((c, c, c), (1, 0, 0), (0, 1, 0), 16, 8, 'F', NOISE3), []) for c in trial]
    slopes = [(b - a) / (trial[1] - trial[0]) for a, b in zip(*g)]
    (v, t), worst = solve([[1, -s] for s in slopes], g[0])
    c = trial[0] + t
    print('lattice at integers %+.7f, value there %.7f (spread %.1g)' % (c, v, worst))
    if worst > 3e-7:
        raise SystemExit('the lattice values do not meet in one point')
    return -c, v


def s_curve(t):
    return t * t * (3 - 2 * t)


def quintic(t):
    return t * t * t * (t * (6 * t - 15) + 10)


def cell_fit(shift):
    """One cell sampled inside: gradient noise through the cubic s-curve fits, the quintic not."""
    pts, vals = [], []
    for kz in range(6):
        z = (kz + 0.5) / 6
        g = pov.precise_grid((3 - shift + 1 / 32, 5 - shift + 1 / 32, 7 - shift + z), (1 / 16, 0, 0),
                             (0, 1 / 16, 0), 16, 16, 'F', NOISE3)
        for j in range(16):
            for i in range(16):
                pts.append(((i + 0.5) / 16, (j + 0.5) / 16, z))
                vals.append(g[j][i])
    worst = {}
    for name, fade in (('cubic', s_curve), ('quintic', quintic)):
        rows = []
        for p in pts:
            s = [fade(t) for t in p]
            row = [1.0]
            for c in range(8):
                d = [(c >> k) & 1 for k in range(3)]
                w = 1.0
                for k in range(3):
                    w *= s[k] if d[k] else 1 - s[k]
                row += [w * (p[k] - d[k]) for k in range(3)]
            rows.append(row)
        worst[name] = solve(rows, vals)[1]
    print('one cell, gradient noise: largest residual %.1g with the cubic s-curve, %.1g with the quintic'
          % (worst['cubic'], worst['quintic']))
    if worst['cubic'] > 2e-7:
        raise SystemExit('generator 3 is not cubic gradient noise')


def lattice_gradients(shift, o, d, n):
    """Central-difference gradients at the lattice points o + i d (o in lattice units)."""
    out = []
    for k in range(3):
        e = [0.0] * 3
        e[k] = H
        decl = NOISE3 + '#declare G = function(a,b,c) { (F(a+%r,b+%r,c+%r)-F(a-%r,b-%r,c-%r))/%r }\n' % (
            e[0], e[1], e[2], e[0], e[1], e[2], 2 * H)
        out.append(pov.precise_grid(tuple(t - shift for t in o), d, (0, 0, 0), n, 1, 'G', decl, 0.2, 0.5)[0])
    return [[out[k][i] for k in range(3)] for i in range(n)]


def nearest_index(table, keyed, v):
    """The index of the table gradient v was measured from (the gradients differ by > 1e-3)."""
    k = tuple(round(t * 100) for t in v)
    cands = keyed.get(k)
    if cands is None:
        cands = range(len(table))
    best = min(cands, key=lambda i: max(abs(table[i][t] - v[t]) for t in range(3)))
    if max(abs(table[best][t] - v[t]) for t in range(3)) > 1e-4:
        best = min(range(len(table)), key=lambda i: max(abs(table[i][t] - v[t]) for t in range(3)))
        if max(abs(table[best][t] - v[t]) for t in range(3)) > 1e-4:
            raise SystemExit('a lattice gradient is not in the z line')
    return best


def hash_tables(shift):
    """G (gradients in the order of the z line at x = y = 0) and P, from three lattice lines."""
    zline = lattice_gradients(shift, (0, 0, 0), (0, 0, 1), 2 * N)
    if max(abs(zline[i][t] - zline[i + N][t]) for i in range(N) for t in range(3)) > 1e-5:
        raise SystemExit('the z line does not repeat every 2048')
    T = zline[:N]
    if min(max(abs(T[i][t] - T[j][t]) for t in range(3)) for i in range(N) for j in range(i + 1, min(N, i + 40))) < 1e-3:
        print('warning: close gradients in the z line')
    keyed = {}
    for i, g in enumerate(T):
        keyed.setdefault(tuple(round(t * 100) for t in g), []).append(i)
    Y = [nearest_index(T, keyed, v) for v in lattice_gradients(shift, (0, 0, 0), (0, 1, 0), N)]
    X = [nearest_index(T, keyed, v) for v in lattice_gradients(shift, (0, 0, 0), (1, 0, 0), N)]
    # With index(x, y, z) = P[(P[x] + y) & M] + z and T[k] = G[k + c0], c0 = P[P[0]]:
    # Y[y] = P[(P[0] + y) & M] - c0 and X[x] = P[P[x]] - c0; one P[0] makes both agree.
    found = []
    for p0 in range(N):
        c0 = (p0 - Y[-p0 & M]) & M
        P = [(Y[(k - p0) & M] + c0) & M for k in range(N)]
        if all(((P[P[x]] - c0) & M) == X[x] for x in range(N)):
            found.append((p0, c0, P))
    if len(found) != 1:
        raise SystemExit('%d tables P explain the lattice lines' % len(found))
    p0, c0, P = found[0]
    G = [T[(k - c0) & M] for k in range(N)]
    lengths = [sum(t * t for t in g) ** 0.5 for g in G]
    print('gradient table: %d distinct, central-difference lengths %.6f..%.6f; P[0] = %d, '
          '%d values of P distinct' % (N, min(lengths), max(lengths), p0, len(set(P))))
    if max(lengths) - min(lengths) > 1e-5:
        raise SystemExit('the gradients are not of one length')
    return P, [[t / n for t in g] for g, n in zip(G, lengths)]


def gradient_length(P, G, shift):
    """The gradients' common length, fitted to values inside cells: the central differences
    at the lattice points read it 2.4e-4 too long (with H = 1e-6 and 1e-5 alike), the values
    between lattice points fix it."""
    o, dx, dy = (0.3, 0.2, 0.1), (0.311, 0.0123, 0.097), (0.0171, 0.283, 0.0519)
    g = pov.precise_grid(o, dx, dy, 64, 32, 'F', NOISE3)
    rows, vals = [], []
    for j in range(32):
        for i in range(64):
            if 0.001 < g[j][i] < 0.999:  # bozo's colour map clips
                rows.append([1, model(P, G, shift, 0.0, 1.0, [o[k] + i * dx[k] + j * dy[k] for k in range(3)])])
                vals.append(g[j][i])
    (value, length), worst = solve(rows, vals)
    print('gradient length %.7f, lattice value %.7f (largest residual %.1g)' % (length, value, worst))
    return length


def model(P, G, shift, value, length, p):
    q = [t + shift for t in p]
    i = [int(t // 1) for t in q]
    f = [q[k] - i[k] for k in range(3)]
    s = [s_curve(t) for t in f]
    tot = value
    for c in range(8):
        d = [(c >> k) & 1 for k in range(3)]
        w = 1.0
        for k in range(3):
            w *= s[k] if d[k] else 1 - s[k]
        g = G[(P[(P[(i[0] + d[0]) & M] + i[1] + d[1]) & M] + i[2] + d[2]) & M]
        tot += w * length * sum(g[k] * (f[k] - d[k]) for k in range(3))
    return tot


def verify(P, G, shift, value, length):
    """The model against POV-Ray far from the measured lines (bozo's map clips to [0,1])."""
    worst = 0.0
    for o in ((-3011.3, 1234.71, 20001.37), (517.9, -2049.2, -7.31)):
        dx, dy = (0.311, 0.0123, 0.097), (0.0171, 0.283, 0.0519)
        g = pov.grid(o, dx, dy, 128, 64, 'F', NOISE3)
        worst = max([worst] + [abs(min(1.0, max(0.0, model(P, G, shift, value, length, [o[k] + i * dx[k] + j * dy[k] for k in range(3)]))) - g[j][i])
                               for j in range(64) for i in range(128)])
    print('generator 3: largest difference from POV-Ray %.2g (16-bit output step 1.5e-5)' % worst)
    if worst > 3e-5:
        raise SystemExit('generator 3 model does not match')


def write_tables(P, G, shift, value, length):
    path = os.path.join('core', 'texture', 'noise_gen3_tables.cpp')
    with open(path, 'w') as f:
        f.write('// Generated by tools/measure_noise/measure_gen3.py from POV-Ray 3.7 renders; do not edit.\n'
                '// noise_generator 3\'s lattice (see core/texture/noise_gen3_tables.h).\n'
                '#include "core/texture/noise_gen3_tables.h"\n\nnamespace pss::noise::gen3 {\n\n')
        f.write('const double kLatticeShift = %.7f;\nconst double kLatticeValue = %.7f;\n'
                'const double kGradientLength = %.7f;\n\n' % (shift, value, length))
        f.write('const uint16_t kHash[2048] = {\n%s};\n\n' % ',\n'.join(
            '    ' + ', '.join('%d' % t for t in P[i:i + 16]) for i in range(0, N, 16)))
        f.write('const double kGradient[2048][3] = {\n%s};\n\n' % ',\n'.join(
            '    {%s}' % ', '.join('%.8f' % t for t in g) for g in G))
        f.write('}  // namespace pss::noise::gen3\n')
    print('wrote', path)


def main():
    shift, value = lattice_shift()
    cell_fit(shift)
    P, G = hash_tables(shift)
    length = gradient_length(P, G, shift)
    verify(P, G, shift, value, length)
    write_tables(P, G, shift, value, length)


if __name__ == '__main__':
    main()
