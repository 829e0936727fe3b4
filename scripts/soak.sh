#!/usr/bin/env bash
# Soak run: `snell render` for FRAMES frames at a small size, and the demo
# presenting FRAMES frames under Xvfb, each logging resident memory and live
# Vulkan objects per frame; after warm-up (10 % of the frames) neither may
# grow: objects not at all, the resident set by at most 1 % + 1 MiB
# (tests/soak/check_frame_log.py). Default 2000 frames; CI runs 200.
# Usage: scripts/soak.sh [FRAMES] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-2000}
build=${2:-build}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
"$build/bin/snell" render scenes/default.json --out "$out/render" --size 64x36 --frames "$frames" \
  --frame-log "$out/render.jsonl" >/dev/null
python3 tests/soak/check_frame_log.py "$out/render.jsonl"
if [ -x "$build/bin/snell-demo" ] && command -v xvfb-run >/dev/null; then
  xvfb-run -a "$build/bin/snell-demo" --frames "$frames" --size 160x90 --frame-log "$out/demo.jsonl" >/dev/null
  python3 tests/soak/check_frame_log.py "$out/demo.jsonl"
else
  echo "soak: snell-demo or xvfb-run missing; demo soak not run"
fi
