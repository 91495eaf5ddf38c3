#!/usr/bin/env bash
# pssray against POV-Ray 3.7 on the same machine, in one run: every scene rendered by both,
# alternating, several runs each, and a table of medians.
#
#   bash bench/compare.sh [--runs N] [--size WxH] [--aa T|off] [--threads N] [--scenes "a b"] [--out FILE]
#
# Scenes (bench/scenes/*.pov, plus samples/glass.pss): the bunny as a point set in pssray and as
# a 69,451-triangle mesh2 in POV-Ray (bench/pssray_inc vs bench/povray_inc define `Bunny`),
# phong, glass before a mirror, CSG; the analytic glass-and-mirror sample; a few hundred
# objects from loops. Defaults: 640x480, +A0.3, 3 runs, all cores. Installs povray and GNU time
# when missing and builds pssray (Release) first. Prints, per scene: pixels, pssray and POV-Ray
# median wall seconds, their ratio, the PSNR between the two images, pssray's peak memory and
# point-set projections per hit. Timing is only ever reported here, never tested.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
runs=3 size=640x480 aa=0.3 threads=$(nproc) out=""
scenes="bunny_phong bunny_glass bunny_csg glass many_objects"
while [ $# -gt 0 ]; do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    --size) size=$2; shift 2 ;;
    --aa) aa=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --scenes) scenes=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "usage: bash bench/compare.sh [--runs N] [--size WxH] [--aa T|off] [--threads N] [--scenes \"a b\"] [--out FILE]" >&2; exit 2 ;;
  esac
done
width=${size%x*} height=${size#*x}
# --aa off renders without anti-aliasing
if [ "$aa" = off ]; then pssray_aa=() povray_aa=(-A); else pssray_aa=(--aa "$aa") povray_aa=(+A"$aa"); fi

if ! command -v povray >/dev/null || [ ! -x /usr/bin/time ]; then
  apt-get install -y --no-install-recommends povray povray-includes time >/dev/null
fi
BUILD_DIR=${BUILD_DIR:-build} bash tools/build.sh >/dev/null
pssray=$root/${BUILD_DIR:-build}/pssray
work=$(mktemp -d /tmp/pssray-compare.XXXXXX)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/povray_inc"
cp bench/povray_inc/*.inc "$work/povray_inc/"
python3 bench/make_bunny_mesh2.py bench/data/bunny_mesh.ply "$work/povray_inc/bunny_mesh2.inc"

scene_file() {
  if [ "$1" = glass ]; then echo "$root/samples/glass.pss"; else echo "$root/bench/scenes/$1.pov"; fi
}

# One timed run: wall seconds and peak KiB into $work/time.
run_pssray() {
  /usr/bin/time -f "%e %M" -o "$work/time" "$pssray" "$1" -o "$2" -W "$width" -H "$height" \
    "${pssray_aa[@]}" -j "$threads" -q -L "$root/bench/pssray_inc" -L "$root/samples/data" --stats "$work/stats.json"
}
run_povray() {
  /usr/bin/time -f "%e %M" -o "$work/time" povray -D -V +FN +W"$width" +H"$height" "${povray_aa[@]}" +WT"$threads" \
    +L"$work/povray_inc" +I"$1" +O"$2" > "$work/povray.log" 2>&1 || { tail -5 "$work/povray.log" >&2; return 1; }
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

table=$(mktemp)
printf "%-14s %9s %9s %9s %7s %8s %9s %9s\n" scene pixels pssray_s povray_s ratio psnr_dB peak_MiB proj/hit > "$table"
for s in $scenes; do
  file=$(scene_file "$s")
  : > "$work/p.times"; : > "$work/v.times"; : > "$work/p.mem"
  for ((i = 0; i < runs; i++)); do
    run_pssray "$file" "$work/$s.pssray.png"
    read -r secs kib < "$work/time"; echo "$secs" >> "$work/p.times"; echo "$kib" >> "$work/p.mem"
    run_povray "$file" "$work/$s.povray.png"
    read -r secs _ < "$work/time"; echo "$secs" >> "$work/v.times"
  done
  p=$(median < "$work/p.times") v=$(median < "$work/v.times")
  mem=$(median < "$work/p.mem")
  psnr=$(python3 tools/png_psnr.py "$work/$s.pssray.png" "$work/$s.povray.png")
  pph=$(python3 -c "import json; print('%.2f' % json.load(open('$work/stats.json'))['point_sets']['projections_per_hit_mean'])")
  printf "%-14s %9d %9.2f %9.2f %7.2f %8s %9.1f %9s\n" "$s" $((width * height)) "$p" "$v" \
    "$(echo "$p $v" | awk '{ printf "%.2f", $1 / $2 }')" "$psnr" "$(echo "$mem" | awk '{ print $1 / 1024 }')" "$pph" >> "$table"
done
{
  echo "# bench/compare.sh $(date -u +%Y-%m-%dT%H:%MZ), ${width}x${height} AA $aa, $threads thread(s), median of $runs runs"
  echo "# $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg); $(povray --version 2>&1 | grep -m1 -o 'POV-Ray [0-9.]*' || true)"
  cat "$table"
} | if [ -n "$out" ]; then tee "$out"; else cat; fi
rm -f "$table"
