#pragma once
// objects.N.cube_map.update: whether an object has a dynamic cube map, and
// when its faces are rendered.
// - none: no cube map (the object reflects the environment);
// - every-frame: all six faces, each frame;
// - faces-per-frame:K: all six on the first frame, then K faces a frame,
//   round robin (+X, -X, +Y, -Y, +Z, -Z), the others kept from earlier
//   frames (the graph's history);
// - once: all six on the first frame, none after (a static scene pays
//   nothing after its first frame).
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace snell::scene {

struct CubeUpdate {
  enum class Kind { None, EveryFrame, FacesPerFrame, Once } kind = Kind::EveryFrame;
  int faces = 6;  // faces-per-frame: K in 1..6
};

// Empty when `text` is none of the forms above (K must be an integer in 1..6).
std::optional<CubeUpdate> parse_cube_update(std::string_view text);

// The faces (0..5, the Vulkan cube face order) to render on frame `frame`
// (0 = the first frame this cube exists), in increasing order; none for Kind::None.
std::vector<uint32_t> cube_faces_for_frame(const CubeUpdate& update, uint64_t frame);

} // namespace snell::scene
