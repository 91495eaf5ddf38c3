#!/usr/bin/env python3
"""Finds and checks the rule of POV-Ray 3.7's crackle/cells feature points from its renders
(core/texture/patterns/crackle_points.h, docs/language.md 5.7.2).

How it was found (each step is a command here):
1. `function { pattern { cells } }` read back exactly: a render of mod(F * 256^s, 1) gives the
   next 8 bits of F, so six renders give 48 bits. Every cells value is a whole number / 2^32,
   and cells(0,0,0) = 0.7118189... is the x fraction of cube (0,0,0)'s feature point, read the
   same way from crackle's d^2 at the cube's centre +- h along each axis (`points`).
2. 65536 cubes of one plane hold only 4096 distinct values; every line of 4096 cubes along x,
   y or z holds all of them, and lines along z (or y) at other (x, y) are the first line
   xor-shifted: cells(x,y,z) = W[z ^ V[y ^ U[x]]]. U and V come from the three axis lines
   (`structure`), and V is U itself up to labels: one permutation P with
   cells = W[z ^ P[y ^ P[x]]] (P[0] = 2291).
3. The 12288 point fractions are only 4098 distinct numbers: the first 4098 outputs of MT19937
   with its default seed 5489; a point is three in a row, starting at P[slot].
4. P is the shuffle of 0..4095 that swaps entry i with r % 4096 for i = 4095 down to 0, r the
   numbers (s >> 16) & 0x7fff of s = 1812433253 s + 12345 from s = 0 (tried against
   Fisher-Yates and naive shuffles of several generators and seeds; this one fits all 4096).
5. The second and third distances need cubes two away (`check`: the 5x5x5 search fits, the
   3x3x3 one does not), offset enters as (sum |v|^m + offset^m)^(1/m).

Usage (POV-Ray 3.7 installed; standard library only):
  rule.py check        the rule against fresh exact reads of cells and crackle (about a minute)
  rule.py structure    step 2: derive P from the axis lines and compare it with the shuffle
  rule.py points X Y Z N   exact feature points of cubes (X+i, Y, Z), i < N, as 32-bit fractions
"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'measure_noise'))
import pov  # noqa: E402

N = 4096


def exact(expr, nx, ny, decl, steps=4):
    """Values of expr at the pixels, to 2^-(8 steps + 16): 8 more bits per render."""
    est = pov.render(expr, nx, ny, decl)
    scale = 1
    for _ in range(steps):
        scale *= 256
        fine = pov.render('mod((%s)*%d, 1)' % (expr, scale), nx, ny, decl)
        est = [[(round(e * scale - f) + f) / scale for e, f in zip(er, fr)] for er, fr in zip(est, fine)]
    return est


def whole(v):
    u = v * 2 ** 32
    if abs(u - round(u)) > 1e-2:
        raise RuntimeError('not a whole number / 2^32: %r' % v)
    return round(u)


def cells_line(o, d, n=N, w=64):
    """cells of cubes o + t d, t < n, as 32-bit numbers."""
    t = '(floor(x)+%d*floor(y))' % w
    args = ','.join('(%r+%s*%r)' % (o[k] + 0.5, t, d[k]) for k in range(3))
    v = exact('F(%s)' % args, w, n // w, '#declare F = function { pattern { cells } }\n')
    return [whole(v[c // w][c % w]) for c in range(n)]


def points(o, n, h=0.03):
    """Exact fractions of the feature points of cubes o + (i, 0, 0): d^2 at a start point q and
    q +- h per axis gives p = q + (d^2(q - h) - d^2(q + h)) / 4h; starts are tried until the
    point found lies in the cube."""
    decl = ('#declare F = function { pattern { crackle form <0.5,0,0> } }\n'
            '#declare G = function(cx,cy,cz,m) { F(cx+%r*((m=1)-(m=2)), cy+%r*((m=3)-(m=4)), cz+%r*((m=5)-(m=6))) }\n'
            % (h, h, h))
    found = [None] * n
    for s in [(a, b, c) for a in (0.5, 0.1, 0.9) for b in (0.5, 0.1, 0.9) for c in (0.5, 0.1, 0.9)]:
        if all(found):
            break
        q = [o[k] + s[k] for k in range(3)]
        v = exact('G(%r+floor(x/7), %r, %r, floor(x)-7*floor(x/7))' % tuple(q), 7 * n, 1, decl, 6)[0]
        for i in range(n):
            d2 = [4 * v[7 * i + m] ** 2 for m in range(7)]
            qi = [q[0] + i, q[1], q[2]]
            p = [qi[k] + (d2[2 + 2 * k] - d2[1 + 2 * k]) / (4 * h) for k in range(3)]
            frac = [(p[k] - (o[k] + (i if k == 0 else 0))) * 2 ** 32 for k in range(3)]
            if found[i] is None and all(0 <= f < 2 ** 32 and abs(f - round(f)) < 0.01 for f in frac):
                found[i] = [round(f) for f in frac]
    return found


def mt19937(count, seed=5489):
    st = [seed]
    for i in range(1, 624):
        st.append((1812433253 * (st[-1] ^ (st[-1] >> 30)) + i) & 0xffffffff)
    out, idx = [], 624
    while len(out) < count:
        if idx == 624:
            for i in range(624):
                y = (st[i] & 0x80000000) | (st[(i + 1) % 624] & 0x7fffffff)
                st[i] = st[(i + 397) % 624] ^ (y >> 1) ^ (0x9908b0df if y & 1 else 0)
            idx = 0
        y = st[idx]
        idx += 1
        y ^= y >> 11
        y ^= (y << 7) & 0x9d2c5680
        y ^= (y << 15) & 0xefc60000
        out.append(y ^ (y >> 18))
    return out


def shuffle():
    a, s = list(range(N)), 0
    for i in range(N - 1, -1, -1):
        s = (s * 1812433253 + 12345) & 0xffffffff
        j = ((s >> 16) & 0x7fff) % N
        a[i], a[j] = a[j], a[i]
    return a


P, R = shuffle(), mt19937(N + 2)


def slot(x, y, z):
    return P[(z & 4095) ^ P[(y & 4095) ^ P[x & 4095]]]


def structure():
    x0, y0, z0 = (cells_line((0, 0, 0), d) for d in ((1, 0, 0), (0, 1, 0), (0, 0, 1)))
    at_y = {v: i for i, v in enumerate(y0)}
    at_z = {v: i for i, v in enumerate(z0)}
    u = [at_y[v] for v in x0]  # cells(x,0,0) = cells(0,U[x],0)
    v = [at_z[c] for c in y0]  # cells(0,y,0) = cells(0,0,V[y])
    a = [t for t in range(N) if all(v[i] == u[i ^ t] ^ u[t] for i in range(N))]
    print('one permutation P = U ^ a fits for a =', a)
    if a:
        print('P is the LCG shuffle:', [x ^ a[0] for x in u] == P)
        print('cells of the z line are R[P[slot]]:', all(z0[z] == R[slot(0, 0, z)] for z in range(N)))


def check():
    bad = 0
    for o, d in [((-3000, 17, 4090), (0, 0, 1)), ((5, -77, 1 << 20), (1, 0, 0)), ((123, 4000, -9), (0, 1, 0))]:
        line = cells_line(o, d, 1024, 32)
        bad += sum(line[t] != R[slot(*[o[k] + t * d[k] for k in range(3)])] for t in range(1024))
    print('cells: %d of 3072 cubes differ from the rule' % bad)
    o = (-41, 9, 4095)
    got = points(o, 32)
    bad = sum(got[i] != R[slot(o[0] + i, o[1], o[2]):][:3] for i in range(32))
    print('points: %d of 32 cubes differ from the rule (%d unread)' % (bad, got.count(None)))


def main(argv):
    if argv[1:] == ['check']:
        check()
    elif argv[1:] == ['structure']:
        structure()
    elif len(argv) == 6 and argv[1] == 'points':
        o = tuple(map(int, argv[2:5]))
        for i, f in enumerate(points(o, int(argv[5]))):
            print(o[0] + i, o[1], o[2], *(f or ['unread']))
    else:
        sys.stderr.write(__doc__)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
