#include "engine/scene/cube_update.hpp"

#include <algorithm>
#include <charconv>

namespace snell::scene {

std::optional<CubeUpdate> parse_cube_update(std::string_view text) {
  if (text == "none") return CubeUpdate{CubeUpdate::Kind::None, 0};
  if (text == "every-frame") return CubeUpdate{CubeUpdate::Kind::EveryFrame, 6};
  if (text == "once") return CubeUpdate{CubeUpdate::Kind::Once, 6};
  constexpr std::string_view prefix = "faces-per-frame:";
  if (text.substr(0, prefix.size()) != prefix) return std::nullopt;
  const std::string_view digits = text.substr(prefix.size());
  int k = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), k);
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty() || k < 1 || k > 6)
    return std::nullopt;
  return CubeUpdate{CubeUpdate::Kind::FacesPerFrame, k};
}

std::vector<uint32_t> cube_faces_for_frame(const CubeUpdate& update, uint64_t frame) {
  std::vector<uint32_t> faces;
  if (update.kind == CubeUpdate::Kind::None) return faces;
  if (frame == 0 || update.kind == CubeUpdate::Kind::EveryFrame || update.faces >= 6) {
    if (frame == 0 || update.kind != CubeUpdate::Kind::Once) faces = {0, 1, 2, 3, 4, 5};
    return faces;
  }
  if (update.kind == CubeUpdate::Kind::Once) return faces;
  // Frame 1 starts over at +X: frame f renders faces (f - 1) K .. (f - 1) K + K - 1, mod 6.
  const uint64_t k = uint64_t(update.faces);
  for (uint64_t j = 0; j < k; ++j) faces.push_back(uint32_t(((frame - 1) * k + j) % 6));
  std::sort(faces.begin(), faces.end());
  return faces;
}

} // namespace snell::scene
