#!/bin/sh
# Records POV-Ray 3.7's values of functions.inc's internal functions (all but the noise ones,
# whose noise is POV-Ray's own) at two points each, with arbitrary extra parameters (the
# surface-of-revolution switch on for the _2d curves and algebraic cylinders, off for a second
# pair), into internal_values.txt: `name|arguments|value` per line. tests/test_parser_functions.cpp
# checks pssray against it. Needs Debian's povray 3.7. Usage: make_internal_values.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$tmp/values.pov" "$tmp/calls.txt" <<'PY'
import re, sys
inc = open('/usr/share/povray-3.7/include/functions.inc').read()
names = re.findall(r'#declare (f_[a-z0-9_]+) = function \{ internal\((\d+)\) \}', inc)
# Extra parameter counts, from functions.inc's "N extra parameters required" notes.
extras = {}
for name, _ in names:
    block = inc.split('#declare ' + name + ' = ')[1].split('#declare')[0]
    words = {'One': 1, 'Two': 2, 'Three': 3, 'Four': 4, 'Five': 5, 'Six': 6, 'Seven': 7, 'Ten': 10}
    m = re.search(r'(One|Two|Three|Four|Five|Six|Seven|Ten) (extra )?parameters? required', block, re.I)
    extras[name] = words[m.group(1).capitalize()] if m else 0
# Where functions.inc's notes misspell the count ("paraameters", "Tree") or say none.
extras.update({'f_cross_ellipsoids': 4, 'f_parabolic_torus': 3, 'f_ph': 0, 'f_r': 0, 'f_th': 0})
skip = {'f_noise3d', 'f_noise_generator', 'f_ridged_mf', 'f_hetero_mf', 'f_ridge'}
out = ['#include "functions.inc"']
calls = []
for name, _ in names:
    if name in skip:
        continue
    for sor in ([1, 0] if name.endswith('_2d') or name.startswith('f_algbr') else [None]):
        extra = [0.7, 1.3, 0.5, 0.9, 1.1, 0.6, 0.8, 1.2, 0.4, 1.5][:extras[name]]
        if sor is not None:
            extra[-3] = sor
        for p in [(0.3, 0.7, -0.4), (1.1, -0.6, 0.8)]:
            args = ', '.join(str(v) for v in list(p) + extra)
            calls.append('%s|%s' % (name, args))
            # POV-Ray wraps long console lines: print a short key, joined with the call below.
            out.append('#debug concat("v%d|", str(%s(%s), 0, 9), "\\n")' % (len(calls) - 1, name, args))
open(sys.argv[1], 'w').write('\n'.join(out) + '\n')
open(sys.argv[2], 'w').write('\n'.join(calls) + '\n')
PY
povray -D +W8 +H8 +I"$tmp/values.pov" +O"$tmp/out.png" 2>&1 | grep '^v[0-9]*|' | cut -d'|' -f2 > "$tmp/values.txt"
paste -d'|' "$tmp/calls.txt" "$tmp/values.txt" > "$here/internal_values.txt"
echo "$(wc -l < "$here/internal_values.txt") values"
