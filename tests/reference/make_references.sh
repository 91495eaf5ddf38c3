#!/bin/sh
# Re-renders the POV-Ray 3.7 reference images of tests/reference/scenes/*.pov into
# tests/reference/images/*.png, without anti-aliasing (pssray must match them pixel for
# pixel up to floating point; see tests/test_render_reference.cpp).
# Size: 160x120, except scenes listed in BIG (320x240), which need resolution to be useful.
# Needs Debian's povray 3.7 (apt-get install povray).
# Usage: tests/reference/make_references.sh [NAME ...]   (names: scenes to render, default all)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
BIG="10_area_light"
# Animations: rendered as frames 1 to 3 (NAME1.png, NAME2.png, NAME3.png, POV-Ray's numbering).
ANIMATIONS="76_animation"
mkdir -p "$here/images"
# 54_mesh_bunny reads the bunny as the mesh2 bench/make_bunny_mesh2.py writes from
# bench/data/bunny_mesh.ply (2.5 MB of text, so made here rather than committed).
gen=$(mktemp -d)
trap 'rm -rf "$gen"' EXIT
python3 "$here/../../bench/make_bunny_mesh2.py" --flat "$here/../../bench/data/bunny_mesh.ply" "$gen/bunny_mesh2_flat.inc"
if [ $# -gt 0 ]; then
  set -- $(for n in "$@"; do echo "$here/scenes/$n.pov"; done)
else
  set -- "$here"/scenes/*.pov
fi
for scene in "$@"; do
  name=$(basename "$scene" .pov)
  w=160 h=120
  for b in $BIG; do
    if [ "$b" = "$name" ]; then w=320 h=240; fi
  done
  frames=""
  for a in $ANIMATIONS; do
    if [ "$a" = "$name" ]; then frames="+KFI1 +KFF3"; fi
  done
  # -D: no display (headless); -V: no progress lines; +WT2: thread count does not change
  # non-AA output but keeps logs comparable.
  # +L: image files (scenes/maps/) resolve from the scenes folder, as pssray resolves them.
  if ! povray -D -V +FN +W$w +H$h -A +WT2 $frames +L"$here/scenes" +L"$gen" +I"$scene" +O"$here/images/$name.png" \
      >"$here/images/$name.log" 2>&1; then
    cat "$here/images/$name.log" >&2
    echo "make_references: povray failed on $scene" >&2
    exit 1
  fi
  grep -E "Parse Warning|Possible Parse Error" "$here/images/$name.log" >&2 || true
  rm -f "$here/images/$name.log"
  echo "$name: ${w}x$h${frames:+ ($frames)}"
done
