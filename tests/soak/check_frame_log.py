#!/usr/bin/env python3
"""check_frame_log.py LOG [--warmup-fraction F] [--rss-growth R]

A soak run's frame log (one JSON line per frame: frame, rss_kib,
vulkan_objects): after warm-up (the first F of the frames, default 10 %),
the live Vulkan object count must not change and the resident set must not
grow by more than R (default 1 %) plus 1 MiB of allocator slack."""
import argparse
import json
import sys

ap = argparse.ArgumentParser()
ap.add_argument("log")
ap.add_argument("--warmup-fraction", type=float, default=0.1)
ap.add_argument("--rss-growth", type=float, default=0.01)
a = ap.parse_args()
rows = [json.loads(line) for line in open(a.log) if line.strip()]
if len(rows) < 20:
    sys.exit(f"FAIL: {a.log}: only {len(rows)} frames logged")
start = max(1, int(len(rows) * a.warmup_fraction))
base, last = rows[start], rows[-1]
objects = {r["vulkan_objects"] for r in rows[start:]}
peak = max(r["rss_kib"] for r in rows[start:])
bound = base["rss_kib"] * (1 + a.rss_growth) + 1024
print(f"{a.log}: {len(rows)} frames; after frame {start}: rss {base['rss_kib']} -> {last['rss_kib']} KiB "
      f"(peak {peak}, bound {bound:.0f}), vulkan objects {sorted(objects)}")
ok = True
if len(objects) != 1:
    print(f"FAIL: the live Vulkan object count changed after warm-up: {sorted(objects)}")
    ok = False
if peak > bound:
    print(f"FAIL: resident set grew from {base['rss_kib']} to {peak} KiB (> {100 * a.rss_growth:g} % + 1 MiB)")
    ok = False
sys.exit(0 if ok else 1)
