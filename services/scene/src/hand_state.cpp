#include "hand_state.hpp"

#include <algorithm>
#include <cmath>

namespace showme::scene::detail {

bool contains(const std::vector<std::size_t>& values, std::size_t value) {
  return std::find(values.begin(), values.end(), value) != values.end();
}

void sort_by_distance(std::vector<Candidate>& candidates) {
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
}

bool HandContext::under_hand(std::size_t object, Frame frame) const {
  if (object >= object_sizes.size() || !object_sizes[object]) return false;
  const auto hand_pose = signals.hand_pose(hand, frame);
  const auto pose = signals.object_pose(object, frame);
  if (!hand_pose || !pose) return false;
  const Eigen::Vector3d local = pose->orientation.conjugate() * (hand_pose->position - pose->position);
  const auto& size = *object_sizes[object];
  return std::abs(local.x()) <= 0.5 * size[0] + parameters.footprint_margin &&
         std::abs(local.y()) <= 0.5 * size[1] + parameters.footprint_margin;
}

double HandContext::footprint_area(std::size_t object) const {
  const auto& size = object_sizes[object];
  return size ? (*size)[0] * (*size)[1] : 0.0;
}

}  // namespace showme::scene::detail
