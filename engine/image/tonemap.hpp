#pragma once
// Tone mapping of linear HDR colour to 8-bit sRGB for previews/screenshots.
//
// Per colour channel:  v = curve(exposure * linear), then sRGB OETF (exact
// IEC 61966-2-1 piecewise curve), then round(255 * s) (round half away
// from zero), clamped to 0..255.
//  - exposure is a LINEAR multiplier (1 = unchanged, 2 = one stop brighter);
//    it is not in stops.
//  - AcesFitted: Krzysztof Narkowicz's ACES filmic fit
//    f(x) = x(2.51x + 0.03) / (x(2.43x + 0.59) + 0.14), clamped to [0, 1].
//  - Clamp: f(x) = clamp(x, 0, 1) (no tone curve; for LDR data and tests).
//  - Non-finite input: NaN -> 0, +Inf -> 255, -Inf and negatives -> 0.
// Alpha (channel 3, if present) is not tone mapped or exposed: it is
// round(255 * clamp(a, 0, 1)), NaN alpha -> 255 (opaque, so NaN colour shows
// as black). Images with 3 channels get alpha 255; 1 channel is grey.
#include "engine/image/float_image.hpp"

#include <cstdint>
#include <vector>

namespace snell::image {

enum class ToneCurve { AcesFitted, Clamp };

// Exact sRGB OETF (linear -> encoded), for x in [0, 1]; x <= 0 -> 0, x >= 1 -> 1.
double srgb_oetf(double x);
// Exact sRGB EOTF (encoded -> linear), for s in [0, 1].
double srgb_eotf(double s);
// Narkowicz ACES fit, clamped to [0, 1]; NaN -> 0.
float aces_fitted(float x);
// round(255 * srgb_oetf(x)) with the non-finite rules above.
uint8_t linear_to_srgb8(float x);

// Returns width * height * 4 bytes, RGBA, top row first (ready for write_png_srgb8).
std::vector<uint8_t> tonemap_to_srgb8(const FloatImage& image, float exposure,
                                      ToneCurve curve = ToneCurve::AcesFitted);

} // namespace snell::image
