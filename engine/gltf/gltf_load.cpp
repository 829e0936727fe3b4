// load_gltf: tinygltf parses (with snell's file and image callbacks, which
// cap sizes and never expand paths), then the scene's node hierarchy is
// walked with cycle and depth checks and each primitive read through the
// checked accessors.
#include "engine/gltf/gltf_model.hpp"
#include "engine/gltf/gltf_geometry.hpp"
#include "engine/gltf/gltf_material.hpp"

#include "engine/core/error.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

namespace snell::gltf {
namespace {
namespace fs = std::filesystem;

// The extensions snell reads; any other in extensionsRequired refuses the file.
const std::set<std::string> kSupported = {"KHR_materials_transmission", "KHR_materials_ior", "KHR_materials_volume",
                                          "KHR_materials_dispersion", "KHR_materials_emissive_strength",
                                          "KHR_texture_transform", "KHR_mesh_quantization"};

struct IoState {
  Limits limits;
  uint64_t total = 0;
  std::string origin;
  fs::path base_dir;
  bool allow_files = true;
  std::vector<std::string> image_warnings;
};

// Files: a regular file no larger than the limit, read whole. No path
// expansion (tinygltf's own uses wordexp, which would expand $(...) in a URI).
bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* io = static_cast<IoState*>(user);
  std::error_code ec;
  if (!io->allow_files) return *err = "external files are not allowed here: " + path, false;
  if (!fs::is_regular_file(path, ec)) return *err = "not a readable file: " + path, false;
  const uint64_t size = fs::file_size(path, ec);
  if (ec || size > io->limits.max_file_bytes || io->total + size > io->limits.max_total_bytes)
    return *err = fmt::format("{} ({} bytes) is over the size limit ({} bytes a file, {} in all)", path, size,
                              io->limits.max_file_bytes, io->limits.max_total_bytes), false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return *err = "cannot open " + path, false;
  out->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  io->total += out->size();
  return true;
}
bool file_exists(const std::string& path, void*) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}
std::string expand_identity(const std::string& path, void*) { return path; }
bool write_refused(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  return *err = "snell does not write glTF files", false;
}

bool load_image(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                const unsigned char* bytes, int size, void* user) {
  auto* io = static_cast<IoState*>(user);
  if (image->bufferView >= 0) {
    // tinygltf hands over a bufferView's bytes without checking that the view
    // lies inside its buffer (found by fuzzing): decoded after parsing instead,
    // from the checked view (decode_buffer_view_images).
    image->width = image->height = 0;
    image->image.clear();
    return true;
  }
  try {
    image::Rgba8Image img = image::decode_ldr_rgba8(bytes, size_t(std::max(size, 0)), fmt::format("image {}", index));
    if (io->total + img.rgba.size() > io->limits.max_total_bytes)
      return *err = fmt::format("image {} takes the model over {} bytes", index, io->limits.max_total_bytes), false;
    io->total += img.rgba.size();
    image->width = int(img.width);
    image->height = int(img.height);
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image = std::move(img.rgba);
    return true;
  } catch (const Error& e) {
    // An image snell cannot decode (WebP, a broken file) leaves the model
    // valid: the textures using it are dropped, with a warning.
    io->image_warnings.push_back(fmt::format("{}: {}; textures using it are not drawn", io->origin, e.what()));
    image->width = image->height = 0;
    image->image.clear();
    return true;
  }
}

// Images stored in buffer views, decoded from the checked view (see load_image).
void decode_buffer_view_images(tinygltf::Model& g, IoState& io) {
  for (size_t i = 0; i < g.images.size(); ++i) {
    tinygltf::Image& im = g.images[i];
    if (im.bufferView < 0) continue;
    const std::string ctx = fmt::format("{}: image {}", io.origin, i);
    if (size_t(im.bufferView) >= g.bufferViews.size())
      bad_input("{}: bufferView {} does not exist ({} in the file)", ctx, im.bufferView, g.bufferViews.size());
    const tinygltf::BufferView& v = g.bufferViews[size_t(im.bufferView)];
    if (v.buffer < 0 || size_t(v.buffer) >= g.buffers.size())
      bad_input("{}: bufferView {} names buffer {}, which does not exist", ctx, im.bufferView, v.buffer);
    const auto& b = g.buffers[size_t(v.buffer)].data;
    if (v.byteOffset > b.size() || v.byteLength > b.size() - v.byteOffset)
      bad_input("{}: bufferView {} (offset {}, length {}) runs past the end of buffer {} ({} bytes)", ctx,
                im.bufferView, v.byteOffset, v.byteLength, v.buffer, b.size());
    std::string err;
    im.bufferView = -1;  // load_image decodes it now
    load_image(&im, int(i), &err, nullptr, 0, 0, b.data() + v.byteOffset, int(std::min<size_t>(v.byteLength, INT32_MAX)), &io);
    if (!err.empty()) bad_input("{}: {}", ctx, err);
  }
}

// Integers written as floats (1.0) are integers to the glTF spec but not to
// tinygltf: they are rewritten as integers (base/data/json/integer_written_as_float.gltf).
bool integral_floats_to_integers(nlohmann::json& j, int depth = 0) {
  if (depth > 256) bad_input("JSON nested deeper than 256 levels");
  bool changed = false;
  if (j.is_number_float()) {
    const double v = j.get<double>();
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 9007199254740992.0) {
      j = v >= 0 ? nlohmann::json(uint64_t(v)) : nlohmann::json(int64_t(v));
      return true;
    }
  } else if (j.is_structured()) {
    for (auto& e : j) changed = integral_floats_to_integers(e, depth + 1) || changed;
  }
  return changed;
}

// A .gltf buffer without a uri can only have been the GLB chunk, which a
// .gltf lacks: it is given byteLength zero bytes (as a base64 data URI), so
// that a file the validator accepts loads (base/data/buffer/custom_property.gltf
// and others). Over max_file_bytes it is an error.
std::string normalised_json(const uint8_t* data, size_t size, const std::string& origin, const Limits& limits) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(data, data + size);
  } catch (const std::exception& e) {
    bad_input("{}: invalid glTF: not JSON ({})", origin, e.what());
  }
  const std::string text(reinterpret_cast<const char*>(data), size);
  bool changed = false;
  try {
    changed = integral_floats_to_integers(doc);
  } catch (const Error& e) {
    bad_input("{}: invalid glTF: {}", origin, e.what());
  }
  if (!doc.is_object() || !doc.contains("buffers") || !doc["buffers"].is_array()) return changed ? doc.dump() : text;
  for (auto& b : doc["buffers"]) {
    if (!b.is_object() || b.contains("uri") || !b.contains("byteLength") || !b["byteLength"].is_number_unsigned())
      continue;
    const uint64_t n = b["byteLength"].get<uint64_t>();
    if (n > limits.max_file_bytes)
      bad_input("{}: a buffer without a uri has byteLength {}, over the limit of {} bytes", origin, n, limits.max_file_bytes);
    std::string uri = "data:application/octet-stream;base64,";
    uri.append((n + 2) / 3 * 4, 'A');  // base64 of zero bytes ('A' = 0), padded below
    if (n % 3) uri.replace(uri.size() - (3 - n % 3), 3 - n % 3, 3 - n % 3, '=');
    b["uri"] = std::move(uri);
    changed = true;
  }
  return changed ? doc.dump() : text;
}

glm::dmat4 local_matrix(const tinygltf::Node& n, const std::string& ctx) {
  auto finite_all = [&](const std::vector<double>& v, const char* what) {
    for (double x : v)
      if (!std::isfinite(x)) bad_input("{}: {} holds a value that is not finite", ctx, what);
  };
  if (!n.matrix.empty()) {
    if (n.matrix.size() != 16) bad_input("{}: matrix has {} numbers, not 16", ctx, n.matrix.size());
    finite_all(n.matrix, "matrix");
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[size_t(c * 4 + r)];  // column-major, as glTF
    return m;
  }
  glm::dmat4 m(1.0);
  if (!n.translation.empty()) {
    if (n.translation.size() != 3) bad_input("{}: translation has {} numbers, not 3", ctx, n.translation.size());
    finite_all(n.translation, "translation");
    m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
  }
  if (!n.rotation.empty()) {
    if (n.rotation.size() != 4) bad_input("{}: rotation has {} numbers, not 4", ctx, n.rotation.size());
    finite_all(n.rotation, "rotation");
    glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);  // glTF: x, y, z, w
    const double len = glm::length(q);
    if (!(len > 1e-9)) bad_input("{}: rotation is not a unit quaternion (length {})", ctx, len);
    m = m * glm::mat4_cast(q / len);
  }
  if (!n.scale.empty()) {
    if (n.scale.size() != 3) bad_input("{}: scale has {} numbers, not 3", ctx, n.scale.size());
    finite_all(n.scale, "scale");
    m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
  }
  return m;
}

class Walker {
public:
  Walker(const tinygltf::Model& g, const std::string& origin, const Limits& limits, Model& out)
      : g_(g), origin_(origin), limits_(limits), out_(out), budget_{limits.max_vertices, limits.max_indices},
        on_path_(g.nodes.size(), false) {}

  void node(int index, const glm::dmat4& parent, uint32_t depth) {
    if (index < 0 || size_t(index) >= g_.nodes.size())
      bad_input("{}: node {} does not exist ({} in the file)", origin_, index, g_.nodes.size());
    const std::string ctx = fmt::format("{}: node {}", origin_, index);
    if (on_path_[size_t(index)]) bad_input("{}: is its own ancestor (a cycle in the node hierarchy)", ctx);
    if (depth > limits_.max_depth) bad_input("{}: nested deeper than {} levels", ctx, limits_.max_depth);
    if (++visits_ > limits_.max_node_visits)
      bad_input("{}: the hierarchy has more than {} node instances", origin_, limits_.max_node_visits);
    const tinygltf::Node& n = g_.nodes[size_t(index)];
    const glm::dmat4 world = parent * local_matrix(n, ctx);
    if (n.mesh >= 0) mesh(n.mesh, world, ctx);
    else if (n.mesh < -1) bad_input("{}: mesh {} does not exist", ctx, n.mesh);
    if (n.camera >= 0) camera(n.camera, world, ctx);
    if (n.skin >= 0) warn(ctx + ": skinning is not applied (the bind pose is drawn)");
    on_path_[size_t(index)] = true;
    for (int c : n.children) node(c, world, depth + 1);
    on_path_[size_t(index)] = false;
  }

private:
  void warn(std::string w) {
    if (out_.warnings.size() < 64) out_.warnings.push_back(std::move(w));
  }
  void mesh(int index, const glm::dmat4& world, const std::string& ctx) {
    if (size_t(index) >= g_.meshes.size())
      bad_input("{}: mesh {} does not exist ({} in the file)", ctx, index, g_.meshes.size());
    const auto& prims = g_.meshes[size_t(index)].primitives;
    for (size_t p = 0; p < prims.size(); ++p) {
      const std::string pc = fmt::format("{}: mesh {} primitive {}", origin_, index, p);
      if (!prims[p].targets.empty()) warn(pc + ": morph targets are not applied (the base shape is drawn)");
      const int mat = prims[p].material;
      if (mat < -1 || (mat >= 0 && size_t(mat) >= g_.materials.size()))
        bad_input("{}: material {} does not exist ({} in the file)", pc, mat, g_.materials.size());
      std::string skipped;
      auto m = detail::primitive_mesh(g_, prims[p], world, pc, budget_, &skipped);
      if (!m) {
        warn(skipped);
        continue;
      }
      if (m->indices.empty()) continue;
      out_.primitives.push_back({std::move(*m), mat});
    }
  }
  void camera(int index, const glm::dmat4& world, const std::string& ctx) {
    if (size_t(index) >= g_.cameras.size())
      bad_input("{}: camera {} does not exist ({} in the file)", ctx, index, g_.cameras.size());
    const auto& c = g_.cameras[size_t(index)];
    Camera cam;
    cam.world = world;
    cam.perspective = c.type != "orthographic";
    if (cam.perspective) {
      if (!(c.perspective.yfov > 0 && c.perspective.yfov < 3.14159) || !(c.perspective.znear > 0))
        bad_input("{}: camera {} has yfov {} and znear {} (need 0 < yfov < pi, znear > 0)", ctx, index,
                  c.perspective.yfov, c.perspective.znear);
      cam.yfov_rad = c.perspective.yfov;
      cam.znear = c.perspective.znear;
      cam.zfar = c.perspective.zfar;
    }
    out_.cameras.push_back(cam);
  }

  const tinygltf::Model& g_;
  const std::string& origin_;
  const Limits& limits_;
  Model& out_;
  detail::Budget budget_;
  uint64_t visits_ = 0;
  std::vector<bool> on_path_;
};

Model convert(const tinygltf::Model& g, const std::string& origin, const Limits& limits) {
  Model out;
  for (const std::string& e : g.extensionsRequired)
    if (!kSupported.count(e))
      fail(ErrorKind::Unsupported, "{}: requires the extension {}, which snell does not support", origin, e);
  for (const std::string& e : g.extensionsUsed)
    if (!kSupported.count(e)) out.warnings.push_back(fmt::format("{}: extension {} is not supported; ignored", origin, e));
  for (size_t i = 0; i < g.materials.size(); ++i) {
    try {
      out.materials.push_back(detail::read_material(g, int(i), out.warnings));
    } catch (const Error& e) {
      bad_input("{}: {}", origin, e.what());
    }
  }
  for (const auto& im : g.images) {
    image::Rgba8Image img;
    if (im.width > 0 && im.height > 0 && im.component == 4 && im.bits == 8 &&
        im.image.size() == size_t(im.width) * size_t(im.height) * 4)
      img = {uint32_t(im.width), uint32_t(im.height), im.image};
    out.images.push_back(std::move(img));  // empty: not decoded (a texture using it is skipped)
  }
  for (auto& m : out.materials)  // a texture whose image was not decoded is dropped
    for (TextureRef* t : {&m.base_color_tex, &m.metal_rough_tex, &m.normal_tex, &m.occlusion_tex, &m.emissive_tex})
      if (t->valid() && out.images[size_t(t->image)].rgba.empty()) *t = TextureRef{};

  std::vector<int> roots;
  if (!g.scenes.empty()) {
    const int s = g.defaultScene >= 0 ? g.defaultScene : 0;
    if (size_t(s) >= g.scenes.size()) bad_input("{}: scene {} does not exist ({} in the file)", origin, s, g.scenes.size());
    roots = g.scenes[size_t(s)].nodes;
  } else if (!g.nodes.empty()) {
    // No scene: every node that is nobody's child is a root.
    std::vector<bool> child(g.nodes.size(), false);
    for (const auto& n : g.nodes)
      for (int c : n.children)
        if (c >= 0 && size_t(c) < g.nodes.size()) child[size_t(c)] = true;
    for (size_t i = 0; i < g.nodes.size(); ++i)
      if (!child[i]) roots.push_back(int(i));
    out.warnings.push_back(origin + ": no scene; every root node is drawn");
  }
  Walker walk(g, origin, limits, out);
  for (int r : roots) walk.node(r, glm::dmat4(1.0), 0);
  return out;
}

Model load(const std::string& origin, const Limits& limits, IoState& io,
           const std::function<bool(tinygltf::TinyGLTF&, tinygltf::Model&, std::string&, std::string&)>& parse) {
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&file_exists, &expand_identity, &read_whole_file, &write_refused, &io});
  loader.SetImageLoader(&load_image, &io);
  tinygltf::Model g;
  std::string err, warn;
  bool ok = false;
  try {
    ok = parse(loader, g, err, warn);
  } catch (const std::exception& e) {  // the JSON library under tinygltf
    bad_input("{}: invalid glTF: {}", origin, e.what());
  }
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    bad_input("{}: invalid glTF: {}", origin, err.empty() ? "tinygltf could not parse it" : err);
  }
  decode_buffer_view_images(g, io);
  Model out = convert(g, origin, limits);
  out.warnings.insert(out.warnings.end(), io.image_warnings.begin(), io.image_warnings.end());
  return out;
}

} // namespace

Model load_gltf(const fs::path& file, const Limits& limits) {
  const std::string origin = file.string();
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) bad_input("{}: glTF file not found", origin);
  const uint64_t size = fs::file_size(file, ec);
  if (ec || size > limits.max_file_bytes)
    bad_input("{}: {} bytes is over the glTF size limit of {} bytes", origin, size, limits.max_file_bytes);
  std::ifstream in(file, std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const bool glb = bytes.size() >= 4 && std::equal(bytes.begin(), bytes.begin() + 4, "glTF");
  return load_gltf_memory(bytes.data(), bytes.size(), glb, origin, fs::absolute(file).parent_path(), limits);
}

Model load_gltf_memory(const uint8_t* data, size_t size, bool glb, const std::string& origin,
                       const fs::path& base_dir, const Limits& limits) {
  IoState io{limits, size, origin, base_dir, !base_dir.empty()};
  if (size > limits.max_file_bytes)
    bad_input("{}: {} bytes is over the glTF size limit of {} bytes", origin, size, limits.max_file_bytes);
  const std::string base = base_dir.string();
  return load(origin, limits, io, [&](tinygltf::TinyGLTF& l, tinygltf::Model& g, std::string& err, std::string& warn) {
    if (glb) return l.LoadBinaryFromMemory(&g, &err, &warn, data, unsigned(size), base);
    const std::string text = normalised_json(data, size, origin, limits);
    return l.LoadASCIIFromString(&g, &err, &warn, text.data(), unsigned(text.size()), base);
  });
}

} // namespace snell::gltf
