#!/usr/bin/env bash
# Configures and builds pssray in ${BUILD_DIR:-build} (Release). Extra arguments go to CMake.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
# A new build folder uses Ninja: unlike CMake's Makefiles it compiles a library's sources
# while the library it depends on still builds its precompiled header or links, which keeps
# both cores busy. A folder configured earlier keeps its generator (CMake refuses a change).
generator=()
[[ -f $build_dir/CMakeCache.txt ]] || generator=(-G Ninja)
# PSSRAY_PCH: precompiled headers roughly halve a clean build (see CMakeLists.txt).
cmake -S . -B "$build_dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DPSSRAY_PCH=ON "$@" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
