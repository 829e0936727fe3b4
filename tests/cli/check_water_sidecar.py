#!/usr/bin/env python3
"""check_water_sidecar.py SIDECAR.json RESOLUTION PATCH_M: the Hs figures of `snell water`'s sidecar."""
import json
import sys

path, resolution, patch = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
d = json.load(open(path))
assert d["resolution"] == resolution and d["patch_m"] == patch, d
for k in ("hs_full_spectrum_m", "hs_band_m", "hs_grid_expected_m", "hs_sampling_rel_std", "hs_draws_m",
          "hs_measured_m", "water"):
    assert k in d, (k, sorted(d))
measured, draws, expected, sd = d["hs_measured_m"], d["hs_draws_m"], d["hs_grid_expected_m"], d["hs_sampling_rel_std"]
# The GPU field is this run's draws, to float FFT precision.
assert abs(measured / draws - 1) < 1e-5, ("measured vs draws", measured, draws)
# The draws are one sample of the calibrated spectrum: within 4 standard deviations.
assert 0 < sd < 0.1, ("sampling sd too large for a useful check", sd)
assert abs(measured / expected - 1) < 4 * sd, ("measured vs expected", measured, expected, sd)
# The grid resolves the band: its expected Hs is the band integral's within 2%.
assert abs(expected / d["hs_band_m"] - 1) < 0.02, ("grid vs band", expected, d["hs_band_m"])
print(f"sidecar ok: Hs measured {measured:.6f} m, draws {draws:.6f}, expected {expected:.4f} +- {4 * sd * expected:.4f}")
