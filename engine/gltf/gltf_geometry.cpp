#include "engine/gltf/gltf_geometry.hpp"
#include "engine/gltf/gltf_accessor.hpp"

#include "engine/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <tiny_gltf.h>

namespace snell::gltf::detail {
namespace {

int attribute(const tinygltf::Primitive& p, const char* name) {
  const auto it = p.attributes.find(name);
  return it == p.attributes.end() ? -1 : it->second;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Triangle corners from the primitive's indices (or 0..n-1) for its mode.
std::vector<uint32_t> triangle_list(const std::vector<uint32_t>& idx, int mode) {
  std::vector<uint32_t> out;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    out.assign(idx.begin(), idx.begin() + std::ptrdiff_t(idx.size() / 3 * 3));
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (size_t i = 2; i < idx.size(); ++i) {
      if (i % 2 == 0) out.insert(out.end(), {idx[i - 2], idx[i - 1], idx[i]});
      else out.insert(out.end(), {idx[i - 1], idx[i - 2], idx[i]});  // keeps the winding
    }
  } else {  // fan
    for (size_t i = 2; i < idx.size(); ++i) out.insert(out.end(), {idx[0], idx[i - 1], idx[i]});
  }
  return out;
}

// Tangents from the texture coordinates (per-triangle dP/du accumulated,
// orthogonalised against the normal); w is the bitangent's sign so that
// cross(N, T) w points toward -v (glTF: v = 0 at the top of the image).
void make_tangents(objects::Mesh& mesh) {
  std::vector<glm::dvec3> t(mesh.vertices.size(), glm::dvec3(0.0)), b(mesh.vertices.size(), glm::dvec3(0.0));
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const uint32_t i0 = mesh.indices[i], i1 = mesh.indices[i + 1], i2 = mesh.indices[i + 2];
    const auto& v0 = mesh.vertices[i0];
    const glm::dvec3 e1 = glm::dvec3(mesh.vertices[i1].position - v0.position);
    const glm::dvec3 e2 = glm::dvec3(mesh.vertices[i2].position - v0.position);
    const glm::dvec2 d1 = glm::dvec2(mesh.vertices[i1].uv - v0.uv), d2 = glm::dvec2(mesh.vertices[i2].uv - v0.uv);
    const double det = d1.x * d2.y - d2.x * d1.y;
    if (!(std::abs(det) > 1e-20)) continue;
    const glm::dvec3 dpdu = (e1 * d2.y - e2 * d1.y) / det, dpdv = (e2 * d1.x - e1 * d2.x) / det;
    for (uint32_t k : {i0, i1, i2}) t[k] += dpdu, b[k] += dpdv;
  }
  for (size_t k = 0; k < mesh.vertices.size(); ++k) {
    auto& v = mesh.vertices[k];
    const glm::dvec3 n(v.normal);
    glm::dvec3 tk = t[k] - n * glm::dot(n, t[k]);
    if (!(glm::length(tk) > 1e-12)) {  // no usable uv: any unit vector orthogonal to n
      tk = std::abs(n.x) < 0.9 ? glm::cross(n, glm::dvec3(1, 0, 0)) : glm::cross(n, glm::dvec3(0, 1, 0));
    }
    tk = glm::normalize(tk);
    const double w = glm::dot(glm::cross(n, tk), b[k]) > 0 ? -1.0 : 1.0;
    v.tangent = glm::vec4(glm::vec3(tk), float(w));
  }
}

} // namespace

std::optional<objects::Mesh> primitive_mesh(const tinygltf::Model& m, const tinygltf::Primitive& p,
                                            const glm::dmat4& world, const std::string& ctx, Budget& budget,
                                            std::string* skipped) {
  uint64_t& vertex_budget = budget.vertices;
  if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
      p.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
    if (p.mode < 0 || p.mode > TINYGLTF_MODE_TRIANGLE_FAN) bad_input("{}: mode {} is not a glTF primitive mode", ctx, p.mode);
    *skipped = fmt::format("{}: mode {} (points or lines) is not drawn", ctx, p.mode);
    return std::nullopt;
  }
  const int pos = attribute(p, "POSITION");
  if (pos < 0) bad_input("{}: no POSITION attribute", ctx);
  const size_t n = accessor_count(m, pos, ctx + " POSITION");
  if (n > vertex_budget) bad_input("{}: {} vertices take the model over snell's limit of vertices", ctx, n);
  int comps = 0;
  const std::vector<float> positions =
      read_floats(m, pos, {TINYGLTF_TYPE_VEC3}, comps, ctx + " POSITION");
  auto same_count = [&](int acc, const char* name) {
    if (accessor_count(m, acc, ctx + " " + name) != n)
      bad_input("{}: {} has {} elements, POSITION {}", ctx, name, accessor_count(m, acc, ctx + " " + name), n);
  };
  std::vector<float> normals, uvs, colors, tangents;
  int color_comps = 4;
  if (const int a = attribute(p, "NORMAL"); a >= 0) same_count(a, "NORMAL"), normals = read_floats(m, a, {TINYGLTF_TYPE_VEC3}, comps, ctx + " NORMAL");
  if (const int a = attribute(p, "TEXCOORD_0"); a >= 0) same_count(a, "TEXCOORD_0"), uvs = read_floats(m, a, {TINYGLTF_TYPE_VEC2}, comps, ctx + " TEXCOORD_0");
  if (const int a = attribute(p, "COLOR_0"); a >= 0)
    same_count(a, "COLOR_0"), colors = read_floats(m, a, {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, color_comps, ctx + " COLOR_0");
  if (const int a = attribute(p, "TANGENT"); a >= 0) same_count(a, "TANGENT"), tangents = read_floats(m, a, {TINYGLTF_TYPE_VEC4}, comps, ctx + " TANGENT");

  std::vector<uint32_t> idx;
  if (p.indices >= 0) {
    idx = read_indices(m, p.indices, ctx + " indices");
    for (size_t i = 0; i < idx.size(); ++i)
      if (idx[i] >= n) bad_input("{}: index {} = {} is out of range (POSITION has {} vertices)", ctx, i, idx[i], n);
  } else {
    idx.resize(n);
    for (uint32_t i = 0; i < uint32_t(n); ++i) idx[i] = i;
  }
  // A strip or fan of n indices makes 3 (n - 2) corners: checked before they are made.
  const uint64_t corners = p.mode == TINYGLTF_MODE_TRIANGLES ? idx.size() : 3 * uint64_t(std::max<size_t>(idx.size(), 2) - 2);
  if (corners > budget.indices)
    bad_input("{}: {} triangle corners take the model over snell's limit of indices", ctx, corners);
  const std::vector<uint32_t> tris = triangle_list(idx, p.mode);
  budget.indices -= tris.size();

  objects::Mesh mesh;
  const bool flat = normals.empty();  // the spec: flat normals when none are given
  auto vertex_of = [&](uint32_t k) {
    objects::Vertex v{};
    v.position = {positions[3 * k], positions[3 * k + 1], positions[3 * k + 2]};
    if (!finite(v.position)) bad_input("{}: POSITION {} is not finite ({}, {}, {})", ctx, k, v.position.x, v.position.y, v.position.z);
    if (!flat) v.normal = {normals[3 * k], normals[3 * k + 1], normals[3 * k + 2]};
    if (!uvs.empty()) v.uv = {uvs[2 * k], uvs[2 * k + 1]};
    if (!colors.empty())
      v.color = glm::vec4(colors[size_t(color_comps) * k], colors[size_t(color_comps) * k + 1],
                          colors[size_t(color_comps) * k + 2], color_comps == 4 ? colors[4 * size_t(k) + 3] : 1.0f);
    if (!tangents.empty()) v.tangent = {tangents[4 * k], tangents[4 * k + 1], tangents[4 * k + 2], tangents[4 * k + 3]};
    return v;
  };
  if (flat) {  // one vertex per corner, so each face has its own normal
    if (tris.size() > vertex_budget) bad_input("{}: {} corners take the model over snell's limit of vertices", ctx, tris.size());
    for (uint32_t c : tris) mesh.vertices.push_back(vertex_of(c));
    for (uint32_t i = 0; i < uint32_t(tris.size()); ++i) mesh.indices.push_back(i);
  } else {
    for (uint32_t k = 0; k < uint32_t(n); ++k) mesh.vertices.push_back(vertex_of(k));
    mesh.indices = tris;
  }
  vertex_budget -= mesh.vertices.size();

  // Normals: flat faces where none were given; degenerate ones (zero, not
  // finite) from the area-weighted faces around the vertex, else +Y.
  std::vector<glm::dvec3> face_sum(mesh.vertices.size(), glm::dvec3(0.0));
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const glm::dvec3 a(mesh.vertices[mesh.indices[i]].position), b(mesh.vertices[mesh.indices[i + 1]].position),
        c(mesh.vertices[mesh.indices[i + 2]].position);
    const glm::dvec3 area2 = glm::cross(b - a, c - a);
    for (int k = 0; k < 3; ++k) face_sum[mesh.indices[i + size_t(k)]] += area2;
  }
  for (size_t k = 0; k < mesh.vertices.size(); ++k) {
    auto& v = mesh.vertices[k];
    const double len = glm::length(glm::dvec3(v.normal));
    if (!flat && std::isfinite(len) && len > 1e-6) {
      v.normal = glm::vec3(glm::dvec3(v.normal) / len);
      continue;
    }
    const double fl = glm::length(face_sum[k]);
    v.normal = fl > 0 && std::isfinite(fl) ? glm::vec3(face_sum[k] / fl) : glm::vec3(0, 1, 0);
  }
  // Tangents: given ones must be usable, else all are made.
  bool tangents_ok = !tangents.empty();
  for (const auto& v : mesh.vertices)
    tangents_ok = tangents_ok && finite(glm::vec3(v.tangent)) && glm::length(glm::vec3(v.tangent)) > 1e-6;
  if (!tangents_ok) make_tangents(mesh);

  // Into model space.
  const glm::dmat3 nm = glm::inverseTranspose(glm::dmat3(world));
  const double flip = glm::determinant(glm::dmat3(world)) < 0 ? -1.0 : 1.0;
  for (auto& v : mesh.vertices) {
    const glm::dvec3 p3 = glm::dvec3(world * glm::dvec4(glm::dvec3(v.position), 1.0));
    if (!std::isfinite(p3.x) || !std::isfinite(p3.y) || !std::isfinite(p3.z))
      bad_input("{}: a vertex is not finite after its node's transform", ctx);
    v.position = glm::vec3(p3);
    glm::dvec3 nn = nm * glm::dvec3(v.normal);
    v.normal = glm::length(nn) > 0 ? glm::vec3(glm::normalize(nn)) : glm::vec3(0, 1, 0);
    glm::dvec3 tt = glm::dmat3(world) * glm::dvec3(v.tangent);
    tt = glm::length(tt) > 0 ? glm::normalize(tt) : glm::dvec3(1, 0, 0);
    v.tangent = glm::vec4(glm::vec3(tt), float(v.tangent.w * flip));
  }
  // glTF 2.0, 3.7.2.1: under a transform with a negative determinant the
  // front faces wind clockwise. Baked into model space, they are turned back
  // to counter-clockwise, the one winding the renderer culls by.
  if (flip < 0)
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
  return mesh;
}

} // namespace snell::gltf::detail
