#!/usr/bin/env bash
# Command one: install what is missing, build in Release, render the default
# scene headless into out/ (frame-0000.exr, frame-0000.png, passes.json).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
./build/bin/snell render scenes/default.json --out out --dump-graph
