#include "primitive.hpp"

#include <fmt/format.h>

#include "showme/core/error.hpp"

namespace showme::segmentation::detail {

void PrimitiveMapper::add_transition(const UnitDraft* previous, const UnitDraft* effect,
                                     std::vector<Primitive>& primitives) const {
  const bool had_ho = previous != nullptr && !previous->idle();
  const bool has_ho = effect != nullptr && !effect->idle();
  if (has_ho && !had_ho) {
    const auto& graph = representative(*effect);
    const auto& object = held_object_of(graph);
    primitives.push_back({PrimitiveType::kMoveTo, "", object, relative(graph.hand, object, graph.frame), {}});
    primitives.push_back({PrimitiveType::kGrasp, object, "", std::nullopt, {}});
  }
  if (has_ho && has_background(effect->first())) {
    const auto& background = effect->first().nodes.at(2).name;
    const bool same_oo =
        had_ho && has_background(previous->first()) && previous->first().nodes.at(2).name == background;
    if (!same_oo) {
      const auto& graph = representative(*effect);
      const auto& object = held_object_of(graph);
      primitives.push_back({PrimitiveType::kMoveTo, object, background, relative(object, background, graph.frame), {}});
      if (complexity_of(*effect, parameters_)) {
        primitives.push_back(
            {PrimitiveType::kMovePattern, object, background, std::nullopt, pattern(*effect, object, background)});
      }
    }
  }
  if (had_ho && !has_ho) {
    const auto& object = held_object_of(previous->first());
    if (!has_background(previous->first())) {
      primitives.push_back({PrimitiveType::kMoveAway, object, "", pose(object, previous->end_frame), {}});
    }
    primitives.push_back({PrimitiveType::kRelease, object, "", std::nullopt, {}});
  }
}

std::optional<Pose> PrimitiveMapper::pose(const std::string& element, std::uint64_t frame) const {
  auto value = pose_of_(element, frame);
  if (!value) throw Error(fmt::format("no pose of '{}' at frame {} for a primitive", element, frame));
  return value;
}

std::optional<Pose> PrimitiveMapper::relative(const std::string& element, const std::string& reference,
                                              std::uint64_t frame) const {
  return pose(reference, frame)->inverse() * *pose(element, frame);
}

std::vector<Pose> PrimitiveMapper::pattern(const UnitDraft& unit, const std::string& object,
                                           const std::string& background) const {
  std::vector<Pose> path;
  for (std::uint64_t frame = unit.start_frame; frame <= unit.end_frame;
       frame += static_cast<std::uint64_t>(parameters_.pattern_stride)) {
    path.push_back(*relative(object, background, frame));
  }
  return path;
}

}  // namespace showme::segmentation::detail
