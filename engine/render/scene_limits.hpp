#pragma once
// What a scene asks of the device and of host memory, checked before any work
// (Renderer's first step): render size against the device's image, framebuffer
// and allocation limits; the FFT ocean's resolution against compute limits;
// the CPU memory its spectra need against kCpuMemoryCap. Each failure is
// snell::Error Unsupported (exit 2) naming the scene file, the field, the
// value and the limit, within milliseconds instead of after the work.
#include "engine/scene/scene.hpp"
#include "engine/vk/context.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace snell::render {

// Host memory a scene may ask for before snell refuses it up front.
inline constexpr uint64_t kCpuMemoryCap = 4ull << 30;  // 4 GiB
// Peak host bytes per FFT-ocean cell and cascade (the spectra in double and
// float, the reference copy, upload texels and staging, and on lavapipe the
// device memory too). Measured as peak RSS over the same scene at N = 64:
// snell render N = 2048, one cascade: 184 B per cell; two: 138 B per cell and
// cascade; snell water (which also reads the surface back): 242 B per cell.
inline constexpr uint64_t kOceanHostBytesPerCell = 192;

struct DeviceLimitRow {
  std::string field;  // scene field the limit bounds
  std::string limit;  // the limit, with its value on this device
};

// Throw snell::Error (Unsupported) on the first limit the scene exceeds:
// render size (render.*), FFT ocean (water.resolution, water.cascades), both.
void check_render_limits(const vk::Context& ctx, const scene::Scene& s);
void check_ocean_limits(const vk::Context& ctx, const scene::Scene& s);
void check_scene_limits(const vk::Context& ctx, const scene::Scene& s);

// The device-dependent limits, for `snell scene-fields --device`.
std::vector<DeviceLimitRow> device_limit_rows(const vk::Context& ctx);

} // namespace snell::render
