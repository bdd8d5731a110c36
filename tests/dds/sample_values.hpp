// Fully populated samples of every IDL type — nested sequences, strings, arrays, non-default
// enums, optional members present — shared by the round-trip test and its peer process.
#pragma once

#include <cstdint>
#include <string>

#include "showme/core/element_poses.hpp"
#include "showme/core/execution.hpp"
#include "showme/core/planning.hpp"
#include "showme/core/scene_graph.hpp"
#include "showme/core/segmentation.hpp"
#include "showme/core/task_plan.hpp"
#include "showme/core/trajectory.hpp"

namespace showme::testing {

inline Pose sample_pose(double seed) {
  Pose pose;
  pose.position = {0.1 * seed, -0.25 - seed, 1e-9 * seed};
  pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 + seed, Eigen::Vector3d(1, 2, 3).normalized()));
  return pose;
}

inline Primitive sample_primitive(PrimitiveType type, double seed) {
  Primitive primitive{
      .type = type, .object = "cup_1", .target = "tray", .relative_pose = sample_pose(seed), .pattern = {}};
  for (int i = 0; i < 3; ++i) primitive.pattern.push_back(sample_pose(seed + i));
  return primitive;
}

inline FramePoses sample_frame_poses() {
  return {.demonstration = "demo-α",
          .frame = 1234567890123ULL,
          .time_s = 41.1523,
          .end_of_stream = true,
          .elements = {{"hand", sample_pose(1)}, {"cup", sample_pose(2)}, {"", sample_pose(3)}}};
}

inline SceneGraph sample_scene_graph() {
  SceneGraph graph{.demonstration = "d1",
                   .hand = "right_hand",
                   .frame = 99,
                   .time_s = 3.3,
                   .topology = Topology::kD,
                   .nodes = {},
                   .ho = {"right_hand", "unity_tray", HoType::kContactOnly, 0.731},
                   .oo = std::nullopt};
  graph.nodes.push_back({"right_hand", NodeKind::kHand, sample_pose(1), {}});
  graph.nodes.push_back({"unity_tray", NodeKind::kUnity, sample_pose(2), {"tray", "cup_1", "cup_2"}});
  graph.nodes.push_back({"table_mark", NodeKind::kObject, sample_pose(3), {}});
  graph.oo = OoEdge{"unity_tray", "table_mark", OoType::kSignificant};
  return graph;
}

inline Activity sample_activity(int index) {
  Activity activity{.start_frame = 10u + static_cast<std::uint64_t>(index),
                    .end_frame = 200,
                    .hand = "hand",
                    .object = "cup_1",
                    .units = {},
                    .primitives = {}};
  activity.units.push_back({10, 40, UnitKind::kHO, "cup_1", {}, std::nullopt, OoType::kNone, false});
  activity.units.push_back({41, 90, UnitKind::kHOO, "cup_1", {"cup_1", "tray"}, "scanner", OoType::kTemporary, true});
  activity.primitives.push_back(sample_primitive(PrimitiveType::kMoveTo, 1));
  activity.primitives.push_back(sample_primitive(PrimitiveType::kMovePattern, 2));
  activity.primitives.push_back({PrimitiveType::kRelease, "cup_1", "", std::nullopt, {}});
  return activity;
}

inline Segmentation sample_segmentation() {
  return {.demonstration = "d2", .fps = 30.0, .frames = 900, .activities = {sample_activity(0), sample_activity(1)}};
}

inline TaskPlan sample_task_plan() {
  TaskPlan plan{.demonstration = "d3",
                .behavior_tree_xml = "<root BTCPP_format=\"4\"><BehaviorTree ID=\"task\"/></root>",
                .activities = {}};
  plan.activities.push_back({"hand", "cup_1", sample_activity(0).primitives});
  plan.activities.push_back({"hand", "cup_2", {}});
  return plan;
}

inline JointTrajectory sample_trajectory() {
  JointTrajectory trajectory;
  for (int j = 1; j <= 7; ++j) trajectory.joint_names.push_back("panda_joint" + std::to_string(j));
  for (int i = 0; i < 5; ++i) {
    JointTrajectoryPoint point{.time_from_start = 0.001 * i, .positions = {}, .velocities = {}, .accelerations = {}};
    for (int j = 0; j < 7; ++j) {
      point.positions.push_back(0.1 * i - 0.01 * j);
      point.velocities.push_back(-0.5 * j);
      point.accelerations.push_back(1.5 * i * j);
    }
    trajectory.points.push_back(point);
  }
  return trajectory;
}

inline TrajectoryCommand sample_trajectory_command() {
  return {.robot = "panda", .id = 17, .trajectory = sample_trajectory()};
}

inline TrajectoryResult sample_trajectory_result() {
  return {.robot = "panda",
          .id = 17,
          .outcome = TrajectoryOutcome::kRejected,
          .message = "joint 4 velocity 2.9 > 2.175 rad/s"};
}

inline JointState sample_joint_state() {
  return {.robot = "panda",
          .time_s = 12.001,
          .names = sample_trajectory().joint_names,
          .positions = {0, -0.785, 0, -2.356, 0, 1.571, 0.785},
          .velocities = {0, 0, 0, 0, 0, 0, 0.1},
          .gripper_width = 0.0412};
}

inline GripperCommand sample_gripper_command() {
  return {.robot = "panda", .id = 3, .action = GripperAction::kGrasp, .width = 0.05, .speed = 0.05, .force = 40.0};
}

inline NodeStatus sample_node_status() {
  return {.demonstration = "d4",
          .node_id = 12,
          .node_name = "move_to(tray)",
          .node_type = "MoveTo",
          .state = NodeState::kFailure,
          .reason = "planner not available",
          .time_s = 8.5};
}

inline PlanRequest sample_plan_request() {
  PlanRequest request;
  request.start_positions = {0, -0.785, 0, -2.356, 0, 1.571, 0.785};
  request.start_gripper_width = 0.08;
  request.goal_kind = GoalKind::kPrimitive;
  request.goal_positions = {0.1, 0.2};
  request.goal_pose = sample_pose(4);
  request.goal_primitive = sample_primitive(PrimitiveType::kMoveAway, 5);
  request.scene.push_back({"table", ShapeType::kBox, {1.2, 0.8, 0.02}, sample_pose(6)});
  request.scene.push_back({"cup", ShapeType::kCylinder, {0.04, 0.1, 0}, sample_pose(7)});
  request.attached_object = SceneObject{"sponge", ShapeType::kSphere, {0.03, 0, 0}, sample_pose(8)};
  request.allowed_contacts = {"cup", "table"};
  request.planner = "RRTstar";
  request.time_limit_s = 0.5;
  request.velocity_scaling = 0.25;
  request.acceleration_scaling = 0.125;
  return request;
}

inline PlanReply sample_plan_reply() {
  return {.status = PlanStatus::kGoalInCollision,
          .message = "goal: link7 touches shelf",
          .trajectory = sample_trajectory(),
          .gripper_width = 0.034,
          .planning_time_s = 0.012,
          .simplification_time_s = 0.003,
          .parameterization_time_s = 0.0007};
}

}  // namespace showme::testing
