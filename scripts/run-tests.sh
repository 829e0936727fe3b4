#!/usr/bin/env bash
# Command two: build and run the whole test suite (ctest). Every Vulkan test
# runs with the Khronos validation layer and synchronization validation; any
# validation message fails it. Runs on lavapipe when there is no GPU.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSNELL_BUILD_TESTS=ON
cmake --build build -j"$(nproc)"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 600
