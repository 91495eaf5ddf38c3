#!/usr/bin/env bash
# Configures and builds pssray in ${BUILD_DIR:-build} (Release). Extra arguments go to CMake.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
# PSSRAY_PCH: precompiled headers roughly halve a clean build (see CMakeLists.txt).
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DPSSRAY_PCH=ON "$@" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
