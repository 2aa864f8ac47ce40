#!/usr/bin/env bash
# Installs what is missing, builds grainfrac and runs the main job (arguments go to `grainfrac run`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target grainfrac
./build/grainfrac run "$@"
