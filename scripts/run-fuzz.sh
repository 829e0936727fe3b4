#!/usr/bin/env bash
# scripts/run-fuzz.sh LOADER [SECONDS]: fuzz one loader of untrusted input with
# libFuzzer + ASan + UBSan (clang), LOADER = scene | exr | gltf, for SECONDS (default
# 60). Seeds: the project's own files (scenes/, tests/fuzz/seeds/<loader>/,
# the golden EXRs it wrote) and, read-only at run time, the shared corpora in
# ../shared/assets (or SNELL_ASSETS_DIR); none is copied into the repo. The
# growing corpus lives in build-fuzz/corpus/<loader>/ (not in git). A crash,
# leak or timeout (> 10 s) is written to tests/fuzz/regressions/<loader>/,
# which ctest replays in every build (fuzz.<loader>_regressions).
set -euo pipefail
cd "$(dirname "$0")/.."
loader=${1:?usage: scripts/run-fuzz.sh scene|exr|gltf [SECONDS]}
seconds=${2:-60}
case "$loader" in scene|exr|gltf) ;; *) echo "run-fuzz: unknown loader '$loader' (scene, exr, gltf)" >&2; exit 2 ;; esac
./scripts/setup-deps.sh
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_CXX_COMPILER=clang++-14 -DSNELL_FUZZ=ON -DSNELL_BUILD_TESTS=OFF -DSNELL_BUILD_BENCH=OFF \
  -DSNELL_BUILD_DEMO=OFF >/dev/null
cmake --build build-fuzz --target "fuzz_$loader"
assets=${SNELL_ASSETS_DIR:-$(pwd)/../shared/assets}
corpus=build-fuzz/corpus/$loader
mkdir -p "$corpus" "tests/fuzz/regressions/$loader"
seeds=()
if [ "$loader" = scene ]; then
  seeds+=(scenes tests/fuzz/seeds/scene)
elif [ "$loader" = gltf ]; then
  for d in gltf-validator gltf-samples; do [ -d "$assets/$d" ] && seeds+=("$assets/$d"); done
else
  seeds+=(tests/golden)
  [ -d "$assets/openexr-images" ] && seeds+=("$assets/openexr-images")
fi
# A small quarantine: freed memory held by ASan (OpenEXR's buffers too) must not
# trip libFuzzer's -rss_limit_mb by itself.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:quarantine_size_mb=64"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$(pwd)/tests/sanitizers/lsan.supp"
"build-fuzz/tests/fuzz/fuzz_$loader" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=1048576 \
  -print_final_stats=1 -artifact_prefix="tests/fuzz/regressions/$loader/" "$corpus" "${seeds[@]}"
