#!/usr/bin/env bash
# deterministic.sh SNELL SCENE TMPDIR [ARGS...]: the same `snell render`
# command in two processes writes bit-identical EXR frames (and PNGs).
set -u
snell=$1; scene=$2; tmp=$3; shift 3
rm -rf "$tmp/a" "$tmp/b"
"$snell" render "$scene" --out "$tmp/a" "$@" >/dev/null || { echo "FAIL: first run"; exit 1; }
"$snell" render "$scene" --out "$tmp/b" "$@" >/dev/null || { echo "FAIL: second run"; exit 1; }
n=0
for f in "$tmp"/a/frame-*.exr "$tmp"/a/frame-*.png; do
  g="$tmp/b/$(basename "$f")"
  cmp -s "$f" "$g" || { echo "FAIL: $(basename "$f") differs between two processes"; exit 1; }
  n=$((n + 1))
done
[ "$n" -gt 0 ] || { echo "FAIL: no frames written"; exit 1; }
echo "ok: $n files bit-identical across two processes"
