#include "engine/objects/blend_order.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

namespace snell::objects {

std::vector<size_t> back_to_front(const std::vector<glm::dvec3>& centres, const glm::dvec3& eye) {
  std::vector<size_t> order(centres.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return glm::length(centres[a] - eye) > glm::length(centres[b] - eye);
  });
  return order;
}

std::vector<size_t> back_to_front_by_depth(const std::vector<glm::dvec3>& centres, const glm::dvec3& eye,
                                           const glm::dvec3& forward) {
  std::vector<size_t> order(centres.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return glm::dot(centres[a] - eye, forward) > glm::dot(centres[b] - eye, forward);
  });
  return order;
}

} // namespace snell::objects
