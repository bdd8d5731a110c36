// The plans the showme_bt tests share: the paper's cashier (scan a bottle, bag it: docs/algorithm.md,
// "Primitives") and a second activity with the primitives the cashier lacks, with poses whose
// decimal text is not exact.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "showme/core/pose.hpp"
#include "showme/core/task_plan.hpp"

namespace showme::bt::testing {

inline Pose make_pose(double x, double y, double z, double angle, Eigen::Vector3d axis) {
  Pose pose;
  pose.position = {x, y, z};
  pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
  return pose;
}

inline Primitive move_to(std::string target, std::string object, Pose relative_pose) {
  return {PrimitiveType::kMoveTo, std::move(object), std::move(target), relative_pose, {}};
}

inline ActivityPlan cashier_activity() {
  std::vector<Pose> pattern;
  for (int i = 0; i < 5; ++i) {
    pattern.push_back(make_pose(0.1 * i, 1.0 / 3.0, -0.02 * i, 0.7 * i, {1.0, 2.0, 3.0}));
  }
  return {"right_hand",
          "bottle",
          {move_to("bottle", "", make_pose(0.1, -0.2, 0.3, 0.5, {0.0, 0.0, 1.0})),
           {PrimitiveType::kGrasp, "bottle", "", std::nullopt, {}},
           move_to("scanner", "bottle", make_pose(1.0 / 3.0, 2.0 / 7.0, 1e-9, 2.0, {1.0, -1.0, 0.5})),
           {PrimitiveType::kMovePattern, "bottle", "scanner", std::nullopt, pattern},
           move_to("bag", "bottle", make_pose(-0.0, 5e-324, 123.456, 3.0, {0.2, 0.3, -0.9})),
           {PrimitiveType::kRelease, "bottle", "", std::nullopt, {}}}};
}

// Put down away from any background object: move_away carries the release pose.
inline ActivityPlan put_down_activity() {
  return {"left_hand",
          "cup",
          {move_to("cup", "", make_pose(0.05, 0.0, 0.12, 1.0, {0.0, 1.0, 0.0})),
           {PrimitiveType::kGrasp, "cup", "", std::nullopt, {}},
           {PrimitiveType::kMoveAway, "cup", "", make_pose(0.4, 0.6, 0.0, 0.25, {0.0, 0.0, 1.0}), {}},
           {PrimitiveType::kRelease, "cup", "", std::nullopt, {}}}};
}

inline std::vector<ActivityPlan> cashier_plan() { return {cashier_activity(), put_down_activity()}; }

}  // namespace showme::bt::testing
