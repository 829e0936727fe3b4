#include "engine/gltf/gltf_accessor.hpp"

#include "engine/core/error.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

#include <tiny_gltf.h>

namespace snell::gltf::detail {
namespace {

int component_bytes(int type) {
  switch (type) {
  case TINYGLTF_COMPONENT_TYPE_BYTE:
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
  case TINYGLTF_COMPONENT_TYPE_SHORT:
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
  case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
  default: return 0;
  }
}

int type_components(int type) {
  switch (type) {
  case TINYGLTF_TYPE_SCALAR: return 1;
  case TINYGLTF_TYPE_VEC2: return 2;
  case TINYGLTF_TYPE_VEC3: return 3;
  case TINYGLTF_TYPE_VEC4: return 4;
  default: return 0;  // matrices are not vertex attributes
  }
}

// One component at p as the spec decodes it.
float decode(const uint8_t* p, int type, bool normalized) {
  switch (type) {
  case TINYGLTF_COMPONENT_TYPE_FLOAT: {
    float f;
    std::memcpy(&f, p, 4);
    return f;
  }
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0f : float(p[0]);
  case TINYGLTF_COMPONENT_TYPE_BYTE: {
    const auto v = int8_t(p[0]);
    return normalized ? std::max(v / 127.0f, -1.0f) : float(v);
  }
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
    uint16_t v;
    std::memcpy(&v, p, 2);
    return normalized ? v / 65535.0f : float(v);
  }
  case TINYGLTF_COMPONENT_TYPE_SHORT: {
    int16_t v;
    std::memcpy(&v, p, 2);
    return normalized ? std::max(v / 32767.0f, -1.0f) : float(v);
  }
  case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
    uint32_t v;
    std::memcpy(&v, p, 4);
    return float(v);
  }
  }
  return 0.0f;
}

// The bytes of a buffer view, checked to lie inside its buffer.
struct View {
  const uint8_t* data = nullptr;
  size_t size = 0, stride = 0;
};
View view_of(const tinygltf::Model& m, int index, const std::string& ctx) {
  if (index < 0 || size_t(index) >= m.bufferViews.size())
    bad_input("{}: bufferView {} does not exist ({} in the file)", ctx, index, m.bufferViews.size());
  const tinygltf::BufferView& v = m.bufferViews[size_t(index)];
  if (v.buffer < 0 || size_t(v.buffer) >= m.buffers.size())
    bad_input("{}: bufferView {} names buffer {}, which does not exist ({} in the file)", ctx, index, v.buffer,
              m.buffers.size());
  const auto& b = m.buffers[size_t(v.buffer)].data;
  if (v.byteOffset > b.size() || v.byteLength > b.size() - v.byteOffset)
    bad_input("{}: bufferView {} (offset {}, length {}) runs past the end of buffer {} ({} bytes)", ctx, index,
              v.byteOffset, v.byteLength, v.buffer, b.size());
  return {b.data() + v.byteOffset, v.byteLength, v.byteStride};
}

const tinygltf::Accessor& accessor_at(const tinygltf::Model& m, int accessor, const std::string& ctx) {
  if (accessor < 0 || size_t(accessor) >= m.accessors.size())
    bad_input("{}: accessor {} does not exist ({} in the file)", ctx, accessor, m.accessors.size());
  return m.accessors[size_t(accessor)];
}

// The last element must end inside the view: offset + stride (count - 1) + elem <= size.
void check_range(const View& v, size_t offset, size_t stride, size_t count, size_t elem, const std::string& what) {
  if (count == 0) return;
  if (offset > v.size || elem > v.size - offset || (count - 1) > (v.size - offset - elem) / stride)
    bad_input("{}: {} elements of {} bytes, stride {}, from byte {} run past the end of its bufferView ({} bytes)",
              what, count, elem, stride, offset, v.size);
}

// Decodes `count` elements of `comps` components of `ctype` from a view.
void decode_elements(const View& v, size_t offset, size_t stride, size_t count, int comps, int ctype, bool normalized,
                     float* out, const std::string& what) {
  const size_t elem = size_t(comps) * size_t(component_bytes(ctype));
  check_range(v, offset, stride, count, elem, what);
  for (size_t i = 0; i < count; ++i) {
    const uint8_t* p = v.data + offset + i * stride;
    for (int c = 0; c < comps; ++c) out[i * size_t(comps) + size_t(c)] = decode(p + size_t(c) * size_t(component_bytes(ctype)), ctype, normalized);
  }
}
// `count` tightly packed unsigned integers of ctype from byte `offset` of a view.
std::vector<uint32_t> decode_uints(const View& v, size_t offset, size_t count, int ctype, const std::string& what) {
  const size_t size = size_t(component_bytes(ctype));
  if (count && (offset > v.size || (v.size - offset) / size < count))
    bad_input("{}: {} indices of {} bytes from byte {} run past the end of its bufferView ({} bytes)", what, count,
              size, offset, v.size);
  std::vector<uint32_t> out(count);
  const uint8_t* p = v.data + offset;
  for (size_t i = 0; i < count; ++i) {
    if (size == 1) {
      out[i] = p[i];
    } else if (size == 2) {
      uint16_t s;
      std::memcpy(&s, p + 2 * i, 2);
      out[i] = s;
    } else {
      std::memcpy(&out[i], p + 4 * i, 4);
    }
  }
  return out;
}
} // namespace

size_t accessor_count(const tinygltf::Model& m, int accessor, const std::string& ctx) {
  return accessor_at(m, accessor, ctx).count;
}

std::vector<float> read_floats(const tinygltf::Model& m, int index, const std::vector<int>& want_types,
                               int& components, const std::string& ctx) {
  const tinygltf::Accessor& a = accessor_at(m, index, ctx);
  const std::string what = fmt::format("{} (accessor {})", ctx, index);
  if (std::find(want_types.begin(), want_types.end(), a.type) == want_types.end())
    bad_input("{}: type {} is not one this attribute takes", what, a.type);
  components = type_components(a.type);
  const int cbytes = component_bytes(a.componentType);
  if (components == 0 || cbytes == 0) bad_input("{}: componentType {} is not a glTF component type", what, a.componentType);
  if (a.count > (uint64_t(1) << 26)) bad_input("{}: count {} is over snell's limit of 2^26 elements", what, a.count);
  const size_t elem = size_t(components) * size_t(cbytes);
  View v;
  size_t stride = elem;
  if (a.bufferView >= 0) {  // checked before anything is allocated
    v = view_of(m, a.bufferView, what);
    if (v.stride && (v.stride < elem || v.stride % size_t(cbytes) != 0 || v.stride > 252))
      bad_input("{}: byteStride {} does not fit {}-byte elements (4..252, a multiple of the component size)", what,
                v.stride, elem);
    if (v.stride) stride = v.stride;
    check_range(v, a.byteOffset, stride, a.count, elem, what);
  }
  // Without a bufferView the elements start as zeros (the spec's initialisation).
  std::vector<float> out(a.count * size_t(components), 0.0f);
  if (a.bufferView >= 0)
    decode_elements(v, a.byteOffset, stride, a.count, components, a.componentType, a.normalized, out.data(), what);
  if (a.sparse.isSparse) {
    const auto& sp = a.sparse;
    if (sp.count < 0 || size_t(sp.count) > a.count)
      bad_input("{}: sparse count {} is more than the accessor's {} elements", what, sp.count, a.count);
    const int ic = sp.indices.componentType;
    if (ic != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ic != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        ic != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      bad_input("{}: sparse indices componentType {} is not an unsigned integer type", what, ic);
    const size_t n = size_t(sp.count);
    std::vector<float> values(n * size_t(components));
    const View iv = view_of(m, sp.indices.bufferView, what + " sparse indices");
    if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0) bad_input("{}: negative sparse byteOffset", what);
    const std::vector<uint32_t> idx = decode_uints(iv, size_t(sp.indices.byteOffset), n, ic, what + " sparse indices");
    const View vv = view_of(m, sp.values.bufferView, what + " sparse values");
    decode_elements(vv, size_t(sp.values.byteOffset), elem, n, components, a.componentType, a.normalized,
                    values.data(), what + " sparse values");
    for (size_t i = 0; i < n; ++i) {
      const size_t k = idx[i];
      if (k >= a.count)
        bad_input("{}: sparse index {} = {} is outside the accessor's {} elements", what, i, k, a.count);
      std::copy_n(values.begin() + std::ptrdiff_t(i * size_t(components)), components,
                  out.begin() + std::ptrdiff_t(k * size_t(components)));
    }
  }
  return out;
}

std::vector<uint32_t> read_indices(const tinygltf::Model& m, int index, const std::string& ctx) {
  const tinygltf::Accessor& a = accessor_at(m, index, ctx);
  const std::string what = fmt::format("{} (accessor {})", ctx, index);
  const int ct = a.componentType;
  if (a.type != TINYGLTF_TYPE_SCALAR ||
      (ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
       ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
    bad_input("{}: indices must be SCALAR unsigned byte, short or int (type {}, componentType {})", what, a.type, ct);
  if (a.sparse.isSparse) bad_input("{}: sparse indices are not supported", what);
  if (a.bufferView < 0) bad_input("{}: indices without a bufferView", what);
  if (a.count > (uint64_t(1) << 26)) bad_input("{}: count {} is over snell's limit of 2^26 indices", what, a.count);
  const View v = view_of(m, a.bufferView, what);
  if (v.stride && v.stride != size_t(component_bytes(ct)))
    bad_input("{}: indices with byteStride {} (must be tightly packed)", what, v.stride);
  return decode_uints(v, a.byteOffset, a.count, ct, what);
}

} // namespace snell::gltf::detail
