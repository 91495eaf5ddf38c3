#!/usr/bin/env bash
# Installs what is missing, builds, and renders samples/showcase.pss to showcase.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install_deps.sh
bash tools/build.sh
./build/pssray samples/showcase.pss -o showcase.png --width 640 --height 480 --aa 0.3
echo "wrote $(pwd)/showcase.png"
