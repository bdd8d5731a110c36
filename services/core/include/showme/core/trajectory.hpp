// Joint-space motion of the arm and the gripper: trajectories for the 1 kHz controller, the
// controller's verdict on them, joint states and gripper commands.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace showme {

// Radians, rad/s, rad/s^2, one entry per joint in the trajectory's joint order.
struct JointTrajectoryPoint {
  double time_from_start{0.0};
  std::vector<double> positions;
  std::vector<double> velocities;
  std::vector<double> accelerations;
  friend bool operator==(const JointTrajectoryPoint&, const JointTrajectoryPoint&) = default;
};

struct JointTrajectory {
  std::vector<std::string> joint_names;
  std::vector<JointTrajectoryPoint> points;
  friend bool operator==(const JointTrajectory&, const JointTrajectory&) = default;
};

struct TrajectoryCommand {
  std::string robot;
  std::uint64_t id{0};
  JointTrajectory trajectory;
  friend bool operator==(const TrajectoryCommand&, const TrajectoryCommand&) = default;
};

enum class TrajectoryOutcome { kAccepted, kRejected, kSucceeded, kAborted };

struct TrajectoryResult {
  std::string robot;
  std::uint64_t id{0};
  TrajectoryOutcome outcome{TrajectoryOutcome::kAccepted};
  std::string message;
  friend bool operator==(const TrajectoryResult&, const TrajectoryResult&) = default;
};

struct JointState {
  std::string robot;
  double time_s{0.0};
  std::vector<std::string> names;
  std::vector<double> positions;
  std::vector<double> velocities;
  double gripper_width{0.0};
  friend bool operator==(const JointState&, const JointState&) = default;
};

enum class GripperAction { kMove, kGrasp };

// The Franka Hand's full opening (m), for the defaults of the messages core defines without a
// robot model (a plan request's start width, a reply's width). Libraries that have the model read
// it from the URDF (planner::RobotModel::hand()); test_robot_model checks that the two agree.
inline constexpr double kHandFullOpening = 0.08;

// Width in metres (0 to the hand's full opening), speed in m/s, grasp force in N.
struct GripperCommand {
  std::string robot;
  std::uint64_t id{0};
  GripperAction action{GripperAction::kMove};
  double width{0.0};
  double speed{0.1};
  double force{20.0};
  friend bool operator==(const GripperCommand&, const GripperCommand&) = default;
};

}  // namespace showme
