#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer, in
# its own build folder (build-asan/). Any finding stops the test it occurs in
# (halt_on_error; UBSan without recovery). Leaks are reported except inside
# the Vulkan driver stack (tests/sanitizers/lsan.supp says which and why).
# Not part of CI: see the README for how long it takes.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup-deps.sh
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSNELL_SANITIZE=ON -DSNELL_BUILD_TESTS=ON
cmake --build build-asan -j"$(nproc)"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=0:detect_leaks=1:detect_stack_use_after_return=0:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
ctest --test-dir build-asan --output-on-failure -j"$(nproc)" --timeout 1200 "$@"
