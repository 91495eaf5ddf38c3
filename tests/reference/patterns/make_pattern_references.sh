#!/bin/sh
# Renders the POV-Ray 3.7 references of the pattern tests (tests/test_texture_patterns_*.cpp)
# into tests/reference/patterns/<name>.png: 64x64 greyscale, no anti-aliasing, an
# orthographic camera on the plane z = 0 over [-2,2] x [-2,2] (pixel (i, j) sees
# x = (i + 0.5) / 16 - 2, y = 2 - (j + 0.5) / 16), ambient-only finish and no #version, so
# a pixel's level is the pattern value * 255 (legacy output is linear).
# Each case: name, then the pigment body (pattern and modifiers; a continuous pattern gets
# the grey map [0 rgb 0] [1 rgb 1]; list patterns write their grey entries).
# Needs Debian's povray 3.7. Usage: tests/reference/patterns/make_pattern_references.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
MAP='color_map { [0 rgb 0] [1 rgb 1] }'
render() {
  name=$1
  body=$2
  cat >"$tmp/$name.pov" <<POV
camera { orthographic location <0, 0, -1> direction z right 4*x up 4*y }
plane { z, 0 texture { pigment { $body } finish { ambient 1 diffuse 0 } } }
POV
  if ! povray -D -V +FN Grayscale_Output=on +W64 +H64 -A +WT1 +I"$tmp/$name.pov" +O"$here/$name.png" \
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
  render "$name" "$body"
done <"$here/cases.txt"
