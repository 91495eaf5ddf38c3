#!/usr/bin/env bash
# Installs what is missing, builds, and runs all tests through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install_deps.sh
bash tools/build.sh
# Two at a time: every case is its own process and writes only to its own temporary names
# (tests/test_support.h), so cases may run side by side.
ctest --test-dir "${BUILD_DIR:-build}" --output-on-failure -j2
