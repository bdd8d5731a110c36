// A demonstration cut into interaction units and activities, and the primitives each activity
// maps to (SPEC §5).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "showme/core/pose.hpp"
#include "showme/core/scene_graph.hpp"

namespace showme {

enum class UnitKind { kIdle, kHO, kHOO };

struct InteractionUnit {
  std::uint64_t start_frame{0};
  std::uint64_t end_frame{0};
  UnitKind kind{UnitKind::kIdle};
  std::string object;
  std::vector<std::string> unity;
  std::optional<std::string> background;
  OoType oo{OoType::kNone};
  bool complexity{false};
  friend bool operator==(const InteractionUnit&, const InteractionUnit&) = default;
};

enum class PrimitiveType { kMoveTo, kGrasp, kRelease, kMovePattern, kMoveAway };

// `object` is the held object (empty for a move_to that approaches a grasp target); `target` the
// object moved to; `relative_pose` the demonstrated transform the action needs; `pattern` the
// demonstrated path of the held object relative to the target (move_pattern).
struct Primitive {
  PrimitiveType type{PrimitiveType::kMoveTo};
  std::string object;
  std::string target;
  std::optional<Pose> relative_pose;
  std::vector<Pose> pattern;
  friend bool operator==(const Primitive&, const Primitive&) = default;
};

// SPEC §5's notation: move_to(o), move_to(o, bg), grasp(o), release(o), move_pattern(o, bg),
// move_away(o) — for messages, explanations and tests.
[[nodiscard]] std::string primitive_notation(const Primitive& primitive);

struct Activity {
  std::uint64_t start_frame{0};
  std::uint64_t end_frame{0};
  std::string hand;
  std::string object;
  std::vector<InteractionUnit> units;
  std::vector<Primitive> primitives;
  friend bool operator==(const Activity&, const Activity&) = default;
};

struct Segmentation {
  std::string demonstration;
  double fps{30.0};
  std::uint64_t frames{0};
  std::vector<Activity> activities;
  friend bool operator==(const Segmentation&, const Segmentation&) = default;
};

}  // namespace showme
