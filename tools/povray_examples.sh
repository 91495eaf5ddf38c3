#!/usr/bin/env bash
# POV-Ray compatibility runner: renders POV-Ray's own example scenes (Debian's povray-examples)
# with pssray and with POV-Ray 3.7, and says per scene how pssray did and how close the images are.
# It is the team's map of what POV-Ray users hit next; run it by hand (not a CI step) and keep its
# summary in docs/compatibility.md.
#
#   tools/povray_examples.sh [options] [folder-or-scene ...]
#     folder-or-scene  relative to the examples folder (e.g. `textures incdemo`,
#                      `objects/quartic/torus.pov`) or absolute; default: every scene
#     -j N             scenes in parallel (default 1)
#     --pssray PATH    pssray binary (default ./build/pssray)
#     --out DIR        results folder (default build/povray_examples)
#     --timeout S      seconds per render, each renderer (default 60)
#     --keep           keep both images of each scene under DIR/images/
#
# Each scene renders at 160x120 without anti-aliasing, one thread per renderer, with the scene's
# folder and POV-Ray's include folder as library paths, in a fresh folder under /tmp (POV-Ray's
# povray.conf lets scenes write only there and in the working directory). Animation scenes
# (those under animations/, and those that use `clock` and come with an .ini of the same name
# whose Final_Frame is not 1: portfolio/*, advanced/desk/desk.pov) render their first and last
# frame with both renderers, through their .ini and +I<scene> (which overrides the ini's
# Input_File_Name: reflection.ini names a reflect.pov that is not there) (rows `scene.pov@N`);
# pssray may write files (#fopen) only in the fresh folder, as POV-Ray may.
#
# Writes DIR/results.tsv (one row per scene), DIR/skipped.txt and DIR/summary.txt.
set -euo pipefail

EXAMPLES=/usr/share/doc/povray/examples
POV_INCLUDE=/usr/share/povray-3.7/include
TOOLS=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

usage() { sed -n '7,15p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit "${1:-2}"; }

# --- one scene: prints one TSV row --------------------------------------------------------
# Columns: scene, pssray exit, pssray first error, PSNR dB, pssray s, POV-Ray exit, POV-Ray image
# (1/0), POV-Ray s, POV-Ray first error.

seconds_since() { echo "$(date +%s.%N) $1" | awk '{printf "%.2f", $1 - $2}'; }

# The first error line of a log (pattern: an ERE), location made relative to the examples
# folder, tabs out, shortened.
first_error() {
    grep -v 'Possible [A-Za-z]* *Error' "$1" | grep -m1 -E "$2" | sed -e "s#$ROOT/##g" -e "s#$POV_INCLUDE/##g" -e 's/\t/ /g' -e 's/^ *//' | cut -c1-160 || true
}

# The one frame file renderer $2 wrote in folder $1 (name<digits>.png), renamed to name.png.
take_frame() {
    local f
    f=$(find "$1" -maxdepth 1 -name "$2[0-9]*.png" | head -n1)
    [[ -n $f ]] && mv "$f" "$1/$2.png"
    return 0
}

run_one() {
    local scene=${1%@*} frame="" dir rel work start rc_pss rc_pov err_pss err_pov t_pss t_pov psnr pov_ok
    local pss_args=() pov_args=()
    [[ $1 == *@* ]] && frame=${1##*@}
    dir=$(dirname "$scene")
    rel=${scene#"$ROOT"/}${frame:+@$frame}
    work=$(mktemp -d /tmp/povray_examples.XXXXXX)
    if [[ -n $frame ]]; then  # the frame through the scene's ini; the command line overrides it
        pss_args=("${scene%.pov}.ini" +I"$scene" +SF"$frame" +EF"$frame" -A)
        pov_args=("${scene%.pov}.ini" +I"$scene" +SF"$frame" +EF"$frame")
    else
        pss_args=("$scene")
        pov_args=(+I"$scene")
    fi
    pss_args+=(--allow-write "$work")  # POV-Ray's povray.conf lets scenes write in the working folder
    start=$(date +%s.%N)
    rc_pss=0
    (cd "$work" && exec timeout -k 5 "$TIMEOUT" "$PSSRAY" "${pss_args[@]}" -o "$work/pssray.png" \
        -W 160 -H 120 -j 1 -q -L "$dir" -L "$POV_INCLUDE" --allow-read "$ROOT" \
        </dev/null >"$work/pssray.log" 2>&1) || rc_pss=$?
    [[ -n $frame ]] && take_frame "$work" pssray
    t_pss=$(seconds_since "$start")
    err_pss=$(first_error "$work/pssray.log" "error:")
    err_pss=${err_pss#"$rel:"}  # the row names the scene already
    [[ $rc_pss == 124 || $rc_pss == 137 ]] && err_pss="timeout after $TIMEOUT s"
    [[ $rc_pss != 0 && -z $err_pss ]] && err_pss=$(head -n1 "$work/pssray.log" | cut -c1-160)

    start=$(date +%s.%N)
    rc_pov=0
    (cd "$work" && exec timeout -k 5 "$TIMEOUT" povray "${pov_args[@]}" +O"$work/povray.png" \
        +W160 +H120 -A +FN8 -D -P +WT1 +L"$dir" +L"$POV_INCLUDE" \
        </dev/null >"$work/povray.log" 2>&1) || rc_pov=$?
    [[ -n $frame ]] && take_frame "$work" povray
    t_pov=$(seconds_since "$start")
    # Not "Possible Parse Error" (a warning) nor the "Error Stream to console" banner line.
    err_pov=$(first_error "$work/povray.log" 'Error:|Fatal error|Render failed')
    [[ $rc_pov == 124 || $rc_pov == 137 ]] && err_pov="timeout after $TIMEOUT s"
    # POV-Ray can exit 0 after a failed parse, so an image is what counts as a render.
    pov_ok=0
    [[ -s $work/povray.png && $rc_pov == 0 ]] && pov_ok=1
    [[ $pov_ok == 1 ]] && err_pov=""

    psnr=""
    if [[ $rc_pss == 0 && -s $work/pssray.png && $pov_ok == 1 ]]; then
        psnr=$(python3 "$TOOLS/png_psnr.py" "$work/pssray.png" "$work/povray.png" 2>&1 |
               head -n1 | cut -c1-80) || true
    fi
    if [[ $KEEP == 1 ]]; then
        mkdir -p "$OUT/images/$(dirname "$rel")"
        for r in pssray povray; do
            [[ -s $work/$r.png ]] && cp "$work/$r.png" "$OUT/images/${rel%.pov}.$r.png"
        done
    fi
    rm -rf "$work"
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$rel" "$rc_pss" "$err_pss" "$psnr" "$t_pss" \
        "$rc_pov" "$pov_ok" "$t_pov" "$err_pov"
}

# --- setup ----------------------------------------------------------------------------------

install_povray() {
    command -v povray >/dev/null && [[ -d $EXAMPLES ]] && return
    if [[ $(id -u) != 0 ]]; then
        echo "povray_examples: POV-Ray or its examples are missing; run as root to install" \
             "them (apt-get install povray povray-examples)" >&2
        exit 1
    fi
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
        povray povray-examples >/dev/null
}

# Debian compresses some documentation; if any example file is gzipped, work on an unpacked copy.
unpacked_examples() {
    if [[ -z $(find "$EXAMPLES" -name '*.gz' -print -quit) ]]; then
        echo "$EXAMPLES"
        return
    fi
    local copy
    copy=$(mktemp -d /tmp/povray_examples_src.XXXXXX)
    cp -r "$EXAMPLES/." "$copy"
    find "$copy" -name '*.gz' -exec gunzip -f {} +
    echo "$copy"
}

is_animation() {
    local scene=$1 ini=${1%.pov}.ini
    [[ ${scene#"$ROOT"/} == animations/* ]] && return 0
    grep -qw clock "$scene" || return 1
    [[ -f $ini ]] || return 1
    grep -iE '^[[:space:]]*Final_Frame[[:space:]]*=' "$ini" |
        grep -qvE '=[[:space:]]*1[[:space:]]*(;.*)?$'
}

# An ini key's value (the last one given), or $3.
ini_value() {
    local v
    v=$(grep -iE "^[[:space:]]*$2[[:space:]]*=" "$1" | tail -n1 | sed -E 's/^[^=]*=[[:space:]]*//; s/[[:space:]]*(;.*)?$//')
    echo "${v:-$3}"
}

# The first and last frame an animation scene renders (one line when they are the same).
animation_frames() {
    local ini=${1%.pov}.ini first last
    first=$(ini_value "$ini" Subset_Start_Frame "$(ini_value "$ini" Initial_Frame 1)")
    last=$(ini_value "$ini" Subset_End_Frame "$(ini_value "$ini" Final_Frame 1)")
    echo "$first"
    [[ $last == "$first" ]] || echo "$last"
}

list_scenes() {
    local arg path
    for arg in "${TARGETS[@]}"; do
        path=$arg
        [[ $path == /* ]] || path=$ROOT/$arg
        if [[ -d $path ]]; then
            find "$path" -name '*.pov'
        elif [[ -f $path ]]; then
            echo "$path"
        else
            echo "povray_examples: no such folder or scene: $arg" >&2
            exit 2
        fi
    done | sort -u
}

# --- summary --------------------------------------------------------------------------------

# Groups first errors by message: location dropped, numbers replaced by N, quoted names kept
# (so "unsupported keyword 'X'" counts per X).
summarise() {
    local table=$1 skipped=$2
    awk -F'\t' -v skipped="$skipped" -v timeout="$TIMEOUT" '
        function match_at(p, m) { return p == "inf" || (p ~ /^[0-9.]+$/ && p + 0 >= m) }
        NR > 1 {
            n++; folder = $1; sub(/\/.*/, "", folder); f[folder]++
            if ($2 == 0) { pss++; fp[folder]++ }
            if ($7 == 1) { pov++; fv[folder]++ }
            if ($2 == 0 && $7 == 1) both++
            if ($2 == 124 || $2 == 137) tp_out++
            if ($6 == 124 || $6 == 137) tv_out++
            if (match_at($4, 30)) { m30++; f30[folder]++ }
            if (match_at($4, 40)) { m40++; f40[folder]++ }
            tp += $5; tv += $8
        }
        END {
            printf "scenes and animation frames %d (animations without an ini skipped: %d)\n", n, skipped
            printf "pssray renders %d, POV-Ray renders %d, both %d\n", pss, pov, both
            printf "matches: PSNR >= 30 dB %d, >= 40 dB %d\n", m30, m40
            printf "timeouts (%s s): pssray %d, POV-Ray %d\n", timeout, tp_out, tv_out
            printf "wall time: pssray %.0f s, POV-Ray %.0f s\n\n", tp, tv
            printf "per folder: scenes, pssray renders, POV-Ray renders, >= 30 dB, >= 40 dB\n"
            for (k in f) printf "  %-12s %4d %4d %4d %4d %4d\n", k, f[k], fp[k], fv[k], f30[k], f40[k] | "sort"
            close("sort")
        }' "$table"
    printf '\nmost frequent first errors (scenes):\n'
    awk -F'\t' 'NR > 1 && $2 != 0 { e = $3; sub(/^.*error: /, "", e)
                          print (e == "" ? "(no error message, exit " $2 ")" : e) }' "$table" |
        sed -E 's/(^|[^A-Za-z_0-9.])[0-9]+(\.[0-9]+)?/\1N/g' |
        sort | uniq -c | sort -k1,1nr -k2 | head -n 25
}

# --- main -----------------------------------------------------------------------------------

JOBS=1 PSSRAY=./build/pssray OUT=build/povray_examples TIMEOUT=60 KEEP=0 TARGETS=()
while [[ $# -gt 0 ]]; do
    case $1 in
        -j) JOBS=${2:?-j needs a number}; shift ;;
        -j*) JOBS=${1#-j} ;;
        --pssray) PSSRAY=${2:?--pssray needs a path}; shift ;;
        --out) OUT=${2:?--out needs a folder}; shift ;;
        --timeout) TIMEOUT=${2:?--timeout needs seconds}; shift ;;
        --keep) KEEP=1 ;;
        -h|--help) usage 0 ;;
        -*) echo "povray_examples: unknown option $1" >&2; usage ;;
        *) TARGETS+=("$1") ;;
    esac
    shift
done
[[ $JOBS =~ ^[1-9][0-9]*$ ]] || { echo "povray_examples: -j wants a positive number" >&2; exit 2; }
[[ -x $PSSRAY ]] || { echo "povray_examples: no pssray binary at $PSSRAY (build it or use --pssray)" >&2; exit 2; }
PSSRAY=$(cd "$(dirname "$PSSRAY")" && pwd)/$(basename "$PSSRAY")
install_povray
ROOT=$(unpacked_examples)
[[ ${#TARGETS[@]} -gt 0 ]] || TARGETS=("$ROOT")
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
export ROOT PSSRAY TIMEOUT KEEP OUT POV_INCLUDE TOOLS
export -f run_one first_error seconds_since take_frame

: >"$OUT/skipped.txt"
scenes=()
while IFS= read -r scene; do
    if is_animation "$scene"; then
        if [[ -f ${scene%.pov}.ini ]]; then
            while IFS= read -r f; do scenes+=("$scene@$f"); done < <(animation_frames "$scene")
        else
            echo "${scene#"$ROOT"/}" >>"$OUT/skipped.txt"  # an animation without its ini
        fi
    else scenes+=("$scene"); fi
done < <(list_scenes)
[[ ${#scenes[@]} -gt 0 ]] || { echo "povray_examples: no still scenes to render" >&2; exit 1; }

table=$OUT/results.tsv
rows=$(mktemp /tmp/povray_examples_rows.XXXXXX)
echo "scenes and animation frames: ${#scenes[@]}, skipped (animation without ini): $(wc -l <"$OUT/skipped.txt"), jobs: $JOBS"
printf '%s\n' "${scenes[@]}" |
    xargs -d '\n' -P "$JOBS" -I{} bash -c 'run_one "$1"' _ {} |
    tee "$rows" |
    awk -F'\t' '{ printf "%-48s exit %-3s %-8s pssray %6.2fs povray %6.2fs  %s\n", $1, $2,
                  ($4 == "" ? "-" : $4), $5, $8, substr($3, 1, 90); fflush() }'
{
    printf 'scene\tpssray_exit\tpssray_first_error\tpsnr_db\tpssray_s\tpovray_exit\tpovray_image\tpovray_s\tpovray_first_error\n'
    sort "$rows"
} >"$table"
rm -f "$rows"
[[ $ROOT == "$EXAMPLES" ]] || rm -rf "$ROOT"
{
    echo "date $(date -u '+%Y-%m-%d %H:%M UTC'), commit $(git rev-parse --short HEAD 2>/dev/null ||
         echo unknown), pssray $PSSRAY"
    summarise "$table" "$(wc -l <"$OUT/skipped.txt")"
} | tee "$OUT/summary.txt"
echo "table: $table"
