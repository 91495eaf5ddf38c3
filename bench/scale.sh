#!/usr/bin/env bash
# Point sets from 10 thousand to 10 million points: setup (load, kd-tree, balls), normal
# estimation and render times, peak memory per point, and thread scaling from 1 to 2 threads.
#
#   bash bench/scale.sh [--sizes "10000 100000 1000000 10000000"] [--kinds "bunny wavy"]
#                       [--size WxH] [--out FILE] [--plots DIR]
#
# Clouds come from bench_make_cloud: `bunny` spreads N points over the bunny mesh (the bunny
# resampled), `wavy` is a dense synthetic surface (a bumpy sphere). Each cloud is rendered at
# 640x480 without anti-aliasing with its file normals on 1 and on 2 threads, and once with
# `normals estimate` (2 threads) to time normal estimation. Figures come from pssray --stats
# and GNU time. --plots DIR writes time-against-points and time-against-threads plots there
# (gnuplot, installed when missing). Benchmarks print figures; no test depends on them.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
sizes="10000 100000 1000000 10000000" kinds="bunny wavy" size=640x480 out="" plots=""
while [ $# -gt 0 ]; do
  case $1 in
    --sizes) sizes=$2; shift 2 ;;
    --kinds) kinds=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --plots) plots=$2; shift 2 ;;
    *) echo "usage: bash bench/scale.sh [--sizes \"N...\"] [--kinds \"bunny wavy\"] [--size WxH] [--out FILE] [--plots DIR]" >&2; exit 2 ;;
  esac
done
width=${size%x*} height=${size#*x}
[ -x /usr/bin/time ] || apt-get install -y --no-install-recommends time >/dev/null
if [ -n "$plots" ] && ! command -v gnuplot >/dev/null; then
  apt-get install -y --no-install-recommends gnuplot-nox >/dev/null
fi
BUILD_DIR=${BUILD_DIR:-build} bash tools/build.sh >/dev/null
build=$root/${BUILD_DIR:-build}
work=$(mktemp -d /tmp/pssray-scale.XXXXXX)
trap 'rm -rf "$work"' EXIT

# The scene for a cloud: camera framing the bunny (metres) or the unit-size wavy sphere.
write_scene() {  # kind normals
  local cam
  if [ "$1" = bunny ]; then cam='location <-0.017, 0.13, -0.42> look_at <-0.017, 0.11, 0> angle 40'
  else cam='location <0, 0.6, -3.4> look_at <0, 0, 0> angle 40'; fi
  cat > "$work/scene.pov" <<SCENE
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { $cam }
light_source { <-4, 7, -5>, rgb 1 }
background { rgb <0.5, 0.62, 0.8> }
point_set { "cloud.ply" normals $2 pigment { rgb <0.9, 0.75, 0.6> } finish { phong 0.5 } }
SCENE
}

# One render; prints: parse_s setup_s prepare_s render_s wall_s peak_MiB
render() {  # threads
  /usr/bin/time -f "%e" -o "$work/time" "$build/pssray" "$work/scene.pov" -o "$work/out.png" \
    -W "$width" -H "$height" -j "$1" -q --stats "$work/stats.json"
  python3 - "$work/stats.json" "$(cat "$work/time")" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); s = j["seconds"]
print("%.2f %.2f %.2f %.2f %s %.0f" % (s["parse"], s["shape_setup"], s["prepare"], s["render"], sys.argv[2],
                                      j["peak_memory_bytes"] / 2**20))
PY
}

table=$work/table
printf "%-6s %9s %9s %9s %9s %9s %8s %9s %9s %8s\n" kind points setup_s normals_s render1_s render2_s speedup wall2_s peak_MiB B/point > "$table"
for kind in $kinds; do
  for n in $sizes; do
    "$build/bench_make_cloud" "$kind" "$n" "$work/cloud.ply" bench/data/bunny_mesh.ply
    write_scene "$kind" file
    read -r _ _ _ render1 _ _ <<< "$(render 1)"
    read -r _ setup2 _ render2 wall2 peak <<< "$(render 2)"
    write_scene "$kind" estimate
    read -r _ setup_est _ _ _ _ <<< "$(render 2)"
    # Shape setup is reading the file, the kd-tree and the ball hierarchy (and, with
    # `normals estimate`, the estimation: its cost is the difference).
    awk -v k="$kind" -v n="$n" -v s="$setup2" -v se="$setup_est" -v r1="$render1" \
        -v r2="$render2" -v w="$wall2" -v m="$peak" 'BEGIN {
      printf "%-6s %9d %9.2f %9.2f %9.2f %9.2f %8.2f %9.2f %9.0f %8.0f\n", k, n, s, se - s, r1, r2,
             (r2 > 0 ? r1 / r2 : 0), w, m, m * 1048576 / n }' >> "$table"
    rm -f "$work/cloud.ply"
  done
done
{
  echo "# bench/scale.sh $(date -u +%Y-%m-%dT%H:%MZ), ${width}x${height} no AA; $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
  cat "$table"
} | if [ -n "$out" ]; then tee "$out"; else cat; fi

if [ -n "$plots" ]; then
  mkdir -p "$plots"
  for kind in $kinds; do awk -v k="$kind" '$1 == k' "$table" > "$work/$kind.dat"; done
  plot_lines() {  # column title
    local sep="" line=""
    for kind in $kinds; do line="$line$sep'$work/$kind.dat' using 2:$1 with linespoints title '$kind $2'"; sep=", "; done
    echo "$line"
  }
  gnuplot <<GP
set terminal pngcairo size 800,500 noenhanced
set output '$plots/perf_points.png'
set logscale xy
set xlabel 'points'
set ylabel 'seconds'
set title 'pssray: time against points (${width}x${height}, 2 threads)'
set key left top
plot $(plot_lines 3 setup), $(plot_lines 4 'normal estimation'), $(plot_lines 6 render)
set output '$plots/perf_threads.png'
set title 'pssray: render time on 1 and 2 threads'
plot $(plot_lines 5 '1 thread'), $(plot_lines 6 '2 threads')
GP
  echo "plots: $plots/perf_points.png $plots/perf_threads.png"
fi
