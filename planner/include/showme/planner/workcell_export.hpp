// The robot and a workcell as one model for other tools: the robot's URDF (its links, joints and
// collision shapes, each shape also drawn) standing at the workcell's base pose, and the table and
// objects as fixed bodies at their initial poses. URDF for RViz and Foxglove, MJCF for MuJoCo. The
// root frame is the table frame ("world"), the frame of the pose stream.
#pragma once

#include <string>

#include "showme/core/workcell.hpp"
#include "showme/planner/robot_model.hpp"

namespace showme::planner {

// Throws InvalidInputError for a robot URDF urdfdom rejects or one with a mesh (primitives only).
[[nodiscard]] std::string workcell_urdf(const RobotModel& robot, const Workcell& workcell);
// The same in MJCF: hinge and slide joints with their limits, a mimic joint as an equality
// constraint, capsules as MuJoCo capsules, masses from the geometry.
[[nodiscard]] std::string workcell_mjcf(const RobotModel& robot, const Workcell& workcell);

}  // namespace showme::planner
