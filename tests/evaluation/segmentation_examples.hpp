// Small hand-made segmentations for the evaluation tests: activities with primitives (and
// optionally units) written out frame by frame.
#pragma once

#include <string>
#include <vector>

#include "showme/core/segmentation.hpp"

namespace showme::testing {

inline Primitive move_to(const std::string& target) { return {PrimitiveType::kMoveTo, "", target, std::nullopt, {}}; }
inline Primitive move_to(const std::string& object, const std::string& target) {
  return {PrimitiveType::kMoveTo, object, target, std::nullopt, {}};
}
inline Primitive grasp(const std::string& object) { return {PrimitiveType::kGrasp, object, "", std::nullopt, {}}; }
inline Primitive release(const std::string& object) { return {PrimitiveType::kRelease, object, "", std::nullopt, {}}; }
inline Primitive move_away(const std::string& object) {
  return {PrimitiveType::kMoveAway, object, "", std::nullopt, {}};
}

// move_to(o), grasp(o), move_to(o, bg), release(o) over frames start ... end.
inline Activity placement(const std::string& object, const std::string& background, std::uint64_t start,
                          std::uint64_t end) {
  Activity activity;
  activity.start_frame = start;
  activity.end_frame = end;
  activity.hand = "hand";
  activity.object = object;
  activity.primitives = {move_to(object), grasp(object), move_to(object, background), release(object)};
  return activity;
}

inline Segmentation segmentation_of(std::vector<Activity> activities, std::uint64_t frames) {
  Segmentation segmentation;
  segmentation.frames = frames;
  segmentation.activities = std::move(activities);
  return segmentation;
}

}  // namespace showme::testing
