#!/usr/bin/env python3
"""Writes tests/data/noise/povray_samples.tsv: pattern values POV-Ray 3.7 computes at scattered
points, read back from its renders (pov.precise_grid, to about 1e-7), for the unit tests of
core/texture/noise.* and wood's turbulence (tests/test_texture_noise_samples.cpp).

Columns: case, x, y, z, value. Cases: bozo under noise_generator 1, 2 and 3 (the noise in
[0,1]), and wood ramp_wave with turbulence <0.05, 0.13, 0.3> (default octaves 6, lambda 2,
omega 0.5) and with turbulence 0.1 octaves 3 lambda 3; marble ramp_wave turbulence 0.5 under
noise_generator 3; f_noise3d under the default generator and under global noise_generator 3;
agate, and agate agate_turb 0.5 under noise_generator 3; marble ramp_wave turbulence 0.5 and granite
under noise_generator 1 (whose turbulence octaves are the noise itself). Run from the repository root.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pov  # noqa: E402

CASES = [
    ('bozo1', '#declare F = function { pattern { bozo noise_generator 1 } }\n'),
    ('bozo2', '#declare F = function { pattern { bozo noise_generator 2 } }\n'),
    ('bozo3', '#declare F = function { pattern { bozo noise_generator 3 } }\n'),
    ('wood_turb', '#declare F = function { pattern { wood ramp_wave turbulence <0.05, 0.13, 0.3> } }\n'),
    ('wood_turb_oct3', '#declare F = function { pattern { wood ramp_wave turbulence 0.1 octaves 3 '
                       'lambda 3 } }\n'),
    ('f_noise3d_2', '#include "functions.inc"\n#declare F = function { f_noise3d(x, y, z) }\n'),
    ('f_noise3d_3', '#include "functions.inc"\nglobal_settings { noise_generator 3 }\n'
                    '#declare F = function { f_noise3d(x, y, z) }\n'),
    ('marble_turb1', '#declare F = function { pattern { marble ramp_wave turbulence 0.5 noise_generator 1 } }\n'),
    ('granite1', '#declare F = function { pattern { granite noise_generator 1 } }\n'),
    ('agate', '#declare F = function { pattern { agate } }\n'),
    ('agate_half3', '#declare F = function { pattern { agate agate_turb 0.5 noise_generator 3 } }\n'),
    ('marble_turb3', '#declare F = function { pattern { marble ramp_wave turbulence 0.5 noise_generator 3 } }\n'),
]
# Two patches of 6 x 4 points each: near the origin and at large negative and positive
# coordinates (the lattices wrap there).
PATCHES = [((0.37, -1.21, 0.83), (0.713, 0.051, 0.197), (0.083, 0.677, -0.311)),
           ((-1517.3, 2049.61, -7.77), (0.411, -0.127, 0.263), (-0.149, 0.559, 0.377))]


def main():
    path = os.path.join('tests', 'data', 'noise', 'povray_samples.tsv')
    lines = ['# Pattern values read back from POV-Ray 3.7 renders by tools/measure_noise/samples.py.',
             '# case\tx\ty\tz\tvalue']
    for name, decl in CASES:
        for o, dx, dy in PATCHES:
            g = pov.precise_grid(o, dx, dy, 6, 4, 'F', decl)
            for j in range(4):
                for i in range(6):
                    p = [o[k] + i * dx[k] + j * dy[k] for k in range(3)]
                    lines.append('%s\t%.10g\t%.10g\t%.10g\t%.7f' % (name, p[0], p[1], p[2], g[j][i]))
    with open(path, 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print('wrote', path, len(lines) - 2, 'samples')


if __name__ == '__main__':
    main()
