#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) in build-fuzz and fuzzes one of them.
#   bash tools/fuzz.sh <name> [seconds] [extra libFuzzer flags]   e.g. bash tools/fuzz.sh scene 600
# Seeds: tests/fuzz/seeds/<name>/ (committed) plus the working corpus build-fuzz/corpus/<name>/,
# which grows between runs. Crashes land in build-fuzz/crashes/<name>/; a fixed crasher is copied
# to tests/fuzz/regressions/<name>/ so ctest replays it in every build.
set -euo pipefail
cd "$(dirname "$0")/.."
name=${1:?usage: tools/fuzz.sh <name> [seconds]}
seconds=${2:-600}
shift $(( $# >= 2 ? 2 : 1 ))
build=${FUZZ_BUILD_DIR:-build-fuzz}
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPSSRAY_FUZZ=ON >/dev/null
cmake --build "$build" -j"$(nproc)" --target "fuzz_$name"
mkdir -p "$build/corpus/$name" "$build/crashes/$name"
seeds=()
[[ -d tests/fuzz/seeds/$name ]] && seeds+=("tests/fuzz/seeds/$name")
"$build/fuzz_$name" -max_total_time="$seconds" -artifact_prefix="$build/crashes/$name/" \
  -print_final_stats=1 "$@" "$build/corpus/$name" "${seeds[@]}"
