#!/bin/sh
# Renders the POV-Ray 3.7 references of the pattern tests (tests/test_texture_patterns_*.cpp)
# into tests/reference/patterns/<name>.png: 64x64 greyscale, no anti-aliasing, an
# orthographic camera on the plane z = 0 over [-2,2] x [-2,2] (pixel (i, j) sees
# x = (i + 0.5) / 16 - 2, y = 2 - (j + 0.5) / 16), ambient-only finish and no #version, so
# a pixel's level is the pattern value * 255 (legacy output is linear).
# Each case of cases.txt: name, then the pigment body (pattern and modifiers; a continuous
# pattern gets the grey map [0 rgb 0] [1 rgb 1]; list patterns write their grey entries).
# Each case of normal_cases.txt: name, then the normal body, on a white plane lit obliquely.
# Each case of sphere_cases.txt: name, then the pigment body, on a sphere of radius 2.
# Each case of colour_cases.txt: name, then the pigment body, rendered in colour (16-bit RGB),
# for the patterns' default colour maps.
# Needs Debian's povray 3.7. Usage: tests/reference/patterns/make_pattern_references.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
MAP='color_map { [0 rgb 0] [1 rgb 1] }'
render() {
  name=$1
  body=$2
  kind=$3
  if [ "$kind" = normal ]; then
    # A white plane facing the camera, lit by a parallel light from <1, 0, -1> (45 degrees to
    # the right): level = 255 * the perturbed normal . normalize(<1, 0, -1>), so a tilt of the
    # normal along x moves the level linearly.
    cat >"$tmp/$name.pov" <<POV
camera { orthographic location <0, 0, -1> direction z right 4*x up 4*y }
light_source { <1000, 0, -1000> rgb 1 parallel point_at <0, 0, 0> }
plane { -z, 0 texture { pigment { rgb 1 } normal { $body } finish { ambient 0 diffuse 1 } } }
POV
  elif [ "$kind" = sphere ]; then
    # A sphere of radius 2 at the origin filling the view: the normal-dependent patterns.
    cat >"$tmp/$name.pov" <<POV
camera { orthographic location <0, 0, -3> direction z right 4*x up 4*y }
sphere { 0, 2 texture { pigment { $body } finish { ambient 1 diffuse 0 } } }
POV
  else
    cat >"$tmp/$name.pov" <<POV
camera { orthographic location <0, 0, -1> direction z right 4*x up 4*y }
plane { z, 0 texture { pigment { $body } finish { ambient 1 diffuse 0 } } }
POV
  fi
  grey=Grayscale_Output=on
  [ "$kind" = colour ] && grey=+FN16
  if ! povray -D -V +FN $grey +W64 +H64 -A +WT1 +I"$tmp/$name.pov" +O"$here/$name.png" \
      >"$tmp/$name.log" 2>&1; then
    cat "$tmp/$name.log" >&2
    echo "make_pattern_references: povray failed on $name" >&2
    exit 1
  fi
  echo "$name"
}
while IFS='|' read -r name body; do
  case $name in ''|'#'*) continue ;; esac
  body=$(printf '%s' "$body" | sed "s/MAP/$MAP/")
  render "$name" "$body" pigment
done <"$here/cases.txt"
while IFS='|' read -r name body; do
  case $name in ''|'#'*) continue ;; esac
  render "$name" "$body" normal
done <"$here/normal_cases.txt"
while IFS='|' read -r name body; do
  case $name in ''|'#'*) continue ;; esac
  body=$(printf '%s' "$body" | sed "s/MAP/$MAP/")
  render "$name" "$body" sphere
done <"$here/sphere_cases.txt"
while IFS='|' read -r name body; do
  case $name in ''|'#'*) continue ;; esac
  render "$name" "$body" colour
done <"$here/colour_cases.txt"
