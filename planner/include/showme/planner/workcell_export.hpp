// The robot and a workcell as one model for other tools: the robot's URDF (its links, joints and
// collision shapes, each shape also drawn) standing at the workcell's base pose, and the table and
// objects as fixed bodies at their initial poses. URDF for RViz and Foxglove, MJCF for MuJoCo. The
// root frame is the table frame ("world"), the frame of the pose stream.
#pragma once

#include <string>

#include "showme/core/workcell.hpp"
#include "showme/planner/robot_model.hpp"

namespace showme::planner {

// A collision <mesh> is written with its file's absolute path as a file:// URL and its scale, so
// the URDF loads from any folder (RobotModel, urdfdom, RViz). Throws InvalidInputError for a robot
// URDF urdfdom rejects or a mesh of a link outside `robot` that cannot be read.
[[nodiscard]] std::string workcell_urdf(const RobotModel& robot, const Workcell& workcell);
struct MjcfOptions {
  // Off: a model to look at (fixed objects, masses from the geometry). On: the physics world's
  // model (docs/controller.md, "Physics world"): the URDF's inertials and joint dynamics, a torque
  // motor per arm joint ("<joint>", ctrlrange the effort limit), a position servo per finger
  // ("<finger joint>", force-limited by its effort, kp finger_stiffness, its joint damped by
  // finger_damping), the
  // objects as free bodies with their workcell mass and friction, the table top a static plane at
  // the table frame's z = 0 (body "table", or "ground" without a table).
  bool physics{false};
  double timestep{0.001};           // s
  double armature{0.1};             // kg m^2, each arm joint's reflected rotor inertia
  double finger_stiffness{2000.0};  // N/m
  double finger_damping{40.0};      // N s/m
  double impratio{10.0};            // elliptic cones: how much stiffer friction is than the normal
};

// The same in MJCF: hinge and slide joints with their limits, a mimic joint as an equality
// constraint, capsules as MuJoCo capsules, a collision mesh as a mesh geom of the hull the robot
// model checks (its vertices inline in <asset>, so the model needs no file beside it), masses from
// the geometry (or, with options.physics, the physics world's model, where a link's <inertial>
// gives its mass and its geoms add none).
[[nodiscard]] std::string workcell_mjcf(const RobotModel& robot, const Workcell& workcell,
                                        const MjcfOptions& options = {});

}  // namespace showme::planner
