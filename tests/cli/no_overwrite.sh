#!/usr/bin/env bash
# no_overwrite.sh SNELL SCENE OUTDIR: bad input must leave earlier outputs untouched.
set -eu
snell=$1; scene=$2; out=$3
rm -rf "$out"; mkdir -p "$out"
echo "earlier frame" > "$out/frame-0000.png"
echo "earlier exr" > "$out/frame-0000.exr"
set +e
"$snell" render "$scene" --out "$out" --size 64x32 --set render.exposure=-1 >/dev/null 2>&1; rc1=$?
"$snell" render "$scene" --out "$out" --size 64x32 --set environment.type=exr --set environment.path=/nonexistent/x.exr >/dev/null 2>&1; rc2=$?
set -e
[ "$rc1" -eq 2 ] && [ "$rc2" -eq 2 ] || { echo "expected exit 2, got $rc1 $rc2"; exit 1; }
[ "$(cat "$out/frame-0000.png")" = "earlier frame" ] && [ "$(cat "$out/frame-0000.exr")" = "earlier exr" ]
[ ! -e "$out/passes.json" ]
echo "outputs untouched: ok"
