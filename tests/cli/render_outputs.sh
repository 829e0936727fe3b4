#!/usr/bin/env bash
# render_outputs.sh SNELL SCENE OUTDIR: renders with validation and checks the
# files and the shape of passes.json, graph.dot and the culled display pass.
set -eu
snell=$1; scene=$2; out=$3
rm -rf "$out"
"$snell" render "$scene" --out "$out" --size 160x90 --frames 2 --validate --dump-graph
for f in frame-0000.exr frame-0000.png frame-0001.exr frame-0001.png passes.json graph.dot graph.json; do
  [ -s "$out/$f" ] || { echo "missing $out/$f"; exit 1; }
done
python3 - "$out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1] + "/passes.json"))
assert set(d) >= {"device", "frame_ms", "passes", "culled"}, d.keys()
assert d["culled"] == ["tonemap"], d["culled"]
names = [p["name"] for p in d["passes"]]
assert names == ["water_waves", "water_waves_copy", "water_grid", "water_surface", "background", "capture"], names
# Without --profile a frame is one submission; per-pass GPU times only where
# the device's timestamps are real ("timestamps"), else none at all.
assert d["timing"] in ("none", "timestamps"), d["timing"]
for p in d["passes"]:
    assert set(p) == {"name", "queue", "gpu_ms", "cpu_ms"}, p
    assert p["cpu_ms"] >= 0, p
    assert (p["gpu_ms"] is None) == (d["timing"] == "none"), p
    assert p["gpu_ms"] is None or p["gpu_ms"] >= 0, p
dot = open(sys.argv[1] + "/graph.dot").read()
line = [l for l in dot.splitlines() if "tonemap" in l and "label" in l]
assert line and any("culled" in l for l in line), line
print("passes.json and graph.dot ok:", names, "culled", d["culled"])
PY
# --profile times every pass, whatever the device.
"$snell" render "$scene" --out "$out/profiled" --size 160x90 --profile >/dev/null
python3 - "$out/profiled/passes.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert d["timing"] in ("timestamps", "per-pass-submit"), d["timing"]
assert all(p["gpu_ms"] is not None and p["gpu_ms"] > 0 for p in d["passes"]), d["passes"]
print("--profile ok:", d["timing"])
PY
# Same command, same pixels.
"$snell" render "$scene" --out "$out/again" --size 160x90 --frames 2 >/dev/null
cmp "$out/frame-0001.exr" "$out/again/frame-0001.exr"
cmp "$out/frame-0001.png" "$out/again/frame-0001.png"
echo "deterministic: ok"
