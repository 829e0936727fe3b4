#pragma once
// Typed, versioned resource handles (Filament style): write() returns a handle
// with a bumped version; read() depends on the producer of handle.version.
#include <compare>
#include <cstdint>

namespace snell::graph {

template <class Tag>
struct Handle {
  uint32_t index = UINT32_MAX;
  uint32_t version = 0;
  bool valid() const { return index != UINT32_MAX; }
  auto operator<=>(const Handle&) const = default;
};

struct ImageTag {};
struct BufferTag {};
using ImageHandle = Handle<ImageTag>;
using BufferHandle = Handle<BufferTag>;

} // namespace snell::graph
