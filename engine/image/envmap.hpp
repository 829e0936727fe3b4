#pragma once
// EnvMap: an environment map as stored by OpenEXR (see envmap_dirs.hpp for
// the direction <-> pixel conventions).
#include "engine/image/float_image.hpp"

namespace snell::image {

struct EnvMap {
  enum class Layout {
    LatLong, // width == 2 * height; longitude +pi at the left edge, latitude +pi/2 at the top
    Cube,    // OpenEXR cube layout: width w, height 6w, faces +X,-X,+Y,-Y,+Z,-Z stacked top to bottom
  };
  Layout layout = Layout::LatLong;
  FloatImage image; // RGBA float, 4 channels
};

inline const char* layout_name(EnvMap::Layout l) {
  return l == EnvMap::Layout::Cube ? "cube" : "latlong";
}

} // namespace snell::image
