#!/usr/bin/env python3
"""check_report.py DIR: what `snell report --quick` wrote, against its schema and against
figures computed here (Fresnel in double, written out independently of engine/optics), and
the orderings each family's physics promises."""
import json
import math
import os
import re
import sys

out = sys.argv[1]
d = json.load(open(os.path.join(out, "report.json")))
if d["skipped"]:
    # Families whose inputs are missing (the shared assets): a skip, unless CI requires the assets.
    print("skipped families:", d["skipped"])
    sys.exit(1 if os.environ.get("SNELL_REQUIRE_ASSETS") == "1" else 77)
families = [f["name"] for f in d["families"]]
assert families == ["fft", "grid", "fresnel", "environment", "refraction", "screen-refraction", "planar-reflection",
                    "cube-maps", "huge-time", "wind", "depth", "phase-time", "gerstner-query", "optics-edges", "ripples"], families
rows = d["rows"]
for r in rows:
    for k, t in (("family", str), ("setting", str), ("error", (int, float)), ("error_metric", str),
                 ("reference", str), ("ms", (int, float)), ("timing", str), ("default", bool), ("pareto", bool)):
        assert isinstance(r[k], t), (k, r)
    assert math.isfinite(r["error"]) and r["error"] >= 0, r
    assert math.isfinite(r["ms"]) and r["ms"] >= 0, r
    if "x" in r:
        assert isinstance(r["x"]["value"], (int, float)) and r["x"]["label"], r
    assert r["error_metric"] and r["reference"] and r["timing"], r

by = {f: [r for r in rows if r["family"] == f] for f in families}
for f, rs in by.items():
    assert rs, f
    assert any(r["default"] for r in rs), ("no default", f)
    # The front, recomputed: a row is on it when no other is as cheap and as near, and better in one.
    for r in rs:
        beaten = any(o is not r and o["ms"] <= r["ms"] and o["error"] <= r["error"] and
                     (o["ms"] < r["ms"] or o["error"] < r["error"]) for o in rs)
        assert r["pareto"] == (not beaten), ("pareto", r)
    png = open(os.path.join(out, f + ".png"), "rb").read(8)
    assert png == b"\x89PNG\r\n\x1a\n", (f, png)
md = open(os.path.join(out, "report.md")).read()
for f in families:
    assert f"## {f}" in md and f"({f}.png)" in md, f


def setting(f, name):
    m = [r for r in by[f] if r["setting"] == name]
    assert len(m) == 1, (f, name, [r["setting"] for r in by[f]])
    return m[0]


# Fresnel: unpolarised reflectance of a dielectric n from air, and Schlick's form.
def exact(c, n):
    s2 = (1 - c * c) / (n * n)
    ct = math.sqrt(1 - s2)
    rs = (c - n * ct) / (c + n * ct)
    rp = (n * c - ct) / (n * c + ct)
    return 0.5 * (rs * rs + rp * rp)


angles = [math.cos(0.5 * math.pi * i / 900) for i in range(901)]
for n in (1.333, 1.5, 2.42):
    f0 = ((n - 1) / (n + 1)) ** 2
    errs = [abs(f0 + (1 - f0) * (1 - c) ** 5 - exact(c, n)) for c in angles]
    r = setting("fresnel", f"schlick n={n}")
    assert abs(r["error"] - max(errs)) < 1e-9, (n, r["error"], max(errs))
    assert abs(r["extra"]["mean_error"] - sum(errs) / len(errs)) < 1e-9, n
    assert setting("fresnel", f"exact n={n}")["error"] == 0
    cg = [r for r in by["fresnel"] if r["setting"].startswith(f"cg n={n} fitted")][0]
    b, s, p = map(float, re.search(r"bias ([-0-9.]+), scale ([0-9.]+), power ([0-9.]+)", cg["setting"]).groups())
    cg_max = max(abs(min(max(b + s * (1 - c) ** p, 0.0), 1.0) - exact(c, n)) for c in angles)
    assert abs(cg["error"] - cg_max) < 2e-3, (n, cg["error"], cg_max)  # the parameters are printed rounded
print("fresnel: Schlick's and the fitted Cg errors agree with this script's")

ref = by["refraction"]
assert setting("refraction", "reference")["error"] == 0
assert setting("refraction", "double")["error"] < setting("refraction", "single")["error"], ref
print("refraction: double", setting("refraction", "double")["error"], "< single", setting("refraction", "single")["error"])
# Looking through the pane finds the gold ball the tracer sees; the environment alone does not.
assert setting("screen-refraction", "3 steps")["error"] < 0.8 * setting("screen-refraction", "environment only")["error"]
assert setting("screen-refraction", "3 steps")["default"]
print("screen-refraction: 3 steps", setting("screen-refraction", "3 steps")["error"], "< environment only",
      setting("screen-refraction", "environment only")["error"])

assert setting("planar-reflection", "full")["error"] == 0
assert setting("planar-reflection", "1/4")["error"] >= setting("planar-reflection", "1/2")["error"] > 0

none = setting("cube-maps", "none (the environment)")["error"]
for rs in ("32", "64"):
    e = setting("cube-maps", f"{rs} every-frame")["error"]
    assert 0 < e < 0.5 * none, (rs, e, none)
assert setting("cube-maps", "64 every-frame")["error"] <= setting("cube-maps", "32 every-frame")["error"]
# The red box moves: a cube rendered once shows it where it stood, farther than one updated every frame
# (measured 0.047 against 0.022 at 64^2), and costs nothing after its first frame.
for rs in ("32", "64"):
    once = setting("cube-maps", f"{rs} once")
    assert once["error"] > setting("cube-maps", f"{rs} every-frame")["error"] and once["ms"] == 0, once
print("cube maps: every cube nearer than the environment alone (", none, "); 64^2 no farther than 32^2;",
      "once is stale behind the moving box")
# FFT: each doubling of N and each added cascade resolves more of the spectrum; the GPU field is the CPU transform's.
fft = {r["setting"]: r for r in by["fft"]}
for n in (64, 256):
    assert fft[f"N={n} x 2"]["error"] < fft[f"N={n} x 1"]["error"], n
for k in (1, 2):
    assert fft[f"N=256 x {k}"]["error"] < fft[f"N=64 x {k}"]["error"], k
for r in by["fft"]:
    assert 0 < r["error"] < 0.1 and r["extra"]["height_rel_rms_one_cascade"] < 1e-5, r
print("fft: more N and more cascades resolve more; GPU field within", max(r["extra"]["height_rel_rms_one_cascade"] for r in by["fft"]))
# Environment maps at equal memory: more memory is nearer for every map; the sphere map is the farthest at 96 KiB.
env = {r["setting"]: r["error"] for r in by["environment"]}
for param in ("cube", "sphere", "dual-paraboloid", "latlong"):
    assert env[f"{param} 1536 KiB"] < env[f"{param} 96 KiB"], param
assert env["sphere 96 KiB"] > max(env[f"{p} 96 KiB"] for p in ("cube", "dual-paraboloid", "latlong")), env
print("environment: more memory is nearer for each map; the sphere map is the farthest at 96 KiB")
# The projected grid: a coarser grid is farther from the exact surface.
grid = {r["setting"]: r["error"] for r in by["grid"]}
assert 0 < grid["spacing 4 px"] < grid["spacing 8 px"] < grid["spacing 16 px"] < 0.5, grid
assert grid["spacing 4 px"] < 0.06, grid  # measured 0.035; the waves' direction reversed gives 0.43
print("grid: the error grows with the spacing:", grid)
# Stiff and extreme cases stay finite and bounded: the GPU ocean within 1e-6 of the CPU transform up to
# t = 1e8 s and within 1e-3 at 1e12 s (where double's own ulp of omega t is 1e-4 rad), at any wind and depth.
for r in by["huge-time"]:
    assert r["error"] < (1e-6 if r["x"]["value"] <= 1e8 + 1 else 1e-3), r
for r in by["wind"] + by["depth"]:
    assert r["error"] < 1e-6, r
print("stiff: huge times, winds and depths finite and bounded")
# The FFT ocean's frame at t = 1e3 .. 1e9 s is the frame at t mod T (measured 0: the same picture; phases
# from the time narrowed to float instead give 8.4e-5 at 1e3 s and 0.12 at 1e9 s).
for r in by["phase-time"]:
    assert r["error"] < 1e-6, r
print("phase-time: the frame at t is the frame at t mod T up to", max(r["x"]["value"] for r in by["phase-time"]), "s")
# The Gerstner height query: Newton reaches the height (within 1e-5 m of a 1 m wave; the cusps of S = 1 are
# the hardest) in 64 steps at every steepness, and the fixed point after 16 steps is worse the steeper the wave.
gq = {r["setting"]: r["error"] for r in by["gerstner-query"]}
steep = sorted({r["extra"]["steepness"] for r in by["gerstner-query"]})
for s in steep:
    assert gq[f"newton S={s:g} k=64"] < 1e-5, (s, gq)
    assert gq[f"newton S={s:g} k=16"] <= gq[f"fixed-point S={s:g} k=16"], (s, gq)
fixed16 = [gq[f"fixed-point S={s:g} k=16"] for s in steep]
assert fixed16 == sorted(fixed16) and fixed16[-1] > 100 * gq[f"newton S={steep[-1]:g} k=16"], fixed16
print("gerstner-query: Newton converges at every steepness; the fixed point stiffens:", fixed16)
# The shaders' optics at the edges: finite, in range, near the double formulas. At grazing incidence
# within 1e-6 of F; the evaluation (against double at the float-rounded inputs) within 1e-5 except within
# 1e-5 of the critical angle (1e-4 there, where the formula is ill-conditioned); at an index of 1 + 1e-6 and
# cos_i = 1e-3 within 1e-6 (the textbook 1 - eta^2 sin^2 gave 5.5e-4 there).
for r in by["optics-edges"]:
    e = r["extra"]
    assert e["finite"] and 0 <= e["fresnel"] <= 1, r
    if r["setting"].startswith("grazing"):
        assert r["error"] < 1e-6, r
    near_critical = r["setting"].startswith("critical") and r["x"]["value"] <= 1e-5
    assert e["evaluation_error"] < (1e-4 if near_critical else 1e-5), r
    assert e["direction_evaluation_error"] < (1e-4 if near_critical else 1e-6), r
    if r["setting"].startswith("index") and r["setting"].endswith("cos_i = 0.001"):
        assert e["evaluation_error"] < 1e-6, r
print("optics-edges: finite and near the double formulas at grazing, the critical angle and n = 1 + 1e-6")
# The ripple solver against the exact-in-time run: the ADI step conserves its energy (undamped) at every
# step, 10x the explicit limit included, and its error grows with the step; the explicit leapfrog is
# nearer within its limit and blows up past it (1.5x: measured 1e8).
adi = sorted((r for r in by["ripples"] if r["setting"].startswith("ADI ")), key=lambda r: r["x"]["value"])
assert adi[-1]["x"]["value"] >= 10, adi
for r in adi:
    assert abs(r["extra"]["energy_end_over_start"] - 1) < 1e-4 and r["error"] < 3, r
assert [r["error"] for r in adi] == sorted(r["error"] for r in adi), adi
for r in by["ripples"]:
    if r["setting"].startswith("explicit leapfrog"):
        assert (r["error"] > 1e3) if r["x"]["value"] >= 1.5 else (r["error"] < 0.2), r
print("ripples: ADI bounded to", adi[-1]["x"]["value"], "x the explicit limit; leapfrog blows up past it")
print(f"report ok: {len(rows)} rows in {len(families)} families")
