// Straight-line tool motions on the project's Panda: a descent stays on its line (waypoints and
// every 1 kHz sample of the timed path, also timed at a fraction of the speed), steps are at most
// 5 mm and 2 degrees, and a target out of reach, a box in the way and a branch flip each fail with
// their status.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "panda_states.hpp"
#include "showme/core/error.hpp"
#include "showme/planner/cartesian_path.hpp"
#include "showme/planner/collision_world.hpp"
#include "showme/planner/trajectory_timing.hpp"

namespace showme::planner {
namespace {

using testing::ready;

using testing::panda;
using testing::panda_self_collision;

const InverseKinematics& ik() {
  static const InverseKinematics solver(panda());
  return solver;
}

// Hand z pointing down (the approach direction), fingers across the base y axis.
Eigen::Isometry3d hand_down(const Eigen::Vector3d& position) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  pose.translation() = position;
  return pose;
}

Eigen::VectorXd state_at(const Eigen::Isometry3d& pose) {
  const auto q = ik().solve(pose, ready());
  if (!q) throw std::runtime_error("test set-up: no IK solution");
  return *q;
}

double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

TEST(CartesianPath, StraightDescentStaysOnTheLineAtEveryTimedSample) {
  const CollisionWorld world(panda(), panda_self_collision());
  const StateValidity valid = world.validity_function();
  const Eigen::Vector3d top(0.5, 0.1, 0.35);
  const Eigen::Vector3d bottom(0.5, 0.1, 0.15);
  const Eigen::VectorXd start = state_at(hand_down(top));
  const CartesianPath path = plan_cartesian_path(ik(), valid, start, hand_down(bottom));
  ASSERT_EQ(path.status, CartesianPathStatus::kSuccess) << path.message;
  EXPECT_DOUBLE_EQ(path.fraction, 1.0);
  ASSERT_GE(path.waypoints.size(), 41u);  // 0.2 m at <= 5 mm
  EXPECT_LT((panda().tip_pose(path.waypoints.back()).translation() - bottom).norm(), 1e-6);
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    const Eigen::Isometry3d a = panda().tip_pose(path.waypoints[i - 1]);
    const Eigen::Isometry3d b = panda().tip_pose(path.waypoints[i]);
    EXPECT_LE((b.translation() - a.translation()).norm(), 0.005 + 1e-6);
    EXPECT_LT(distance_to_segment(b.translation(), top, bottom), 1e-5);
  }

  const TimedPath timed = time_path(panda(), path.waypoints, valid);
  ASSERT_TRUE(timed.collision_free);
  double worst = 0.0;
  double worst_angle = 0.0;
  const Eigen::Quaterniond down(hand_down(top).linear());
  for (const auto& point : timed.trajectory.points) {
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(point.positions.data(), 7);
    const Eigen::Isometry3d tip = panda().tip_pose(q);
    worst = std::max(worst, distance_to_segment(tip.translation(), top, bottom));
    worst_angle = std::max(worst_angle, Eigen::Quaterniond(tip.linear()).angularDistance(down));
  }
  EXPECT_LT(worst, 0.001) << "a 1 kHz sample leaves the line by " << worst * 1000 << " mm";
  EXPECT_LT(worst_angle, 0.5 * std::numbers::pi / 180.0);
  std::cout << "descent: " << path.waypoints.size() << " waypoints, " << timed.trajectory.points.size()
            << " samples, worst distance from the line " << worst * 1000 << " mm, "
            << worst_angle * 180 / std::numbers::pi << " deg\n";
}

TEST(CartesianPath, ASegmentTimedAtAFractionOfTheSpeedTakesLongerWithinTheLowerLimits) {
  const CollisionWorld world(panda(), panda_self_collision());
  const StateValidity valid = world.validity_function();
  const Eigen::VectorXd start = state_at(hand_down({0.5, 0.1, 0.35}));
  const CartesianPath path = plan_cartesian_path(ik(), valid, start, hand_down({0.5, 0.1, 0.15}));
  ASSERT_EQ(path.status, CartesianPathStatus::kSuccess) << path.message;
  const TimedPath fast = time_segments(panda(), {{path.waypoints, valid}});
  const TimedPath slow = time_segments(panda(), {{path.waypoints, valid, 0.25}});
  // Velocities scaled by a quarter take four times as long, accelerations twice: in between.
  EXPECT_GE(slow.duration_s, 2.0 * fast.duration_s - 1e-3);
  EXPECT_LE(slow.duration_s, 4.0 * fast.duration_s + 1e-3);
  for (const auto& point : slow.trajectory.points) {
    for (std::size_t j = 0; j < 7; ++j) {
      EXPECT_LE(std::abs(point.velocities[j]), 0.25 * panda().limits()[j].velocity * (1 + 1e-6) + 1e-9);
      EXPECT_LE(std::abs(point.accelerations[j]), 0.25 * panda().limits()[j].acceleration * (1 + 1e-6) + 1e-6);
    }
  }
  for (const double fraction : {0.0, -0.5, 1.5, std::nan("")}) {
    EXPECT_THROW((void)time_segments(panda(), {{path.waypoints, valid, fraction}}), InvalidInputError) << fraction;
  }
}

TEST(CartesianPath, RotationStepsAreAtMostTwoDegrees) {
  const CollisionWorld world(panda(), panda_self_collision());
  const Eigen::Isometry3d from = hand_down({0.45, -0.1, 0.3});
  Eigen::Isometry3d to = from;
  to.linear() = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix() * from.linear();
  const CartesianPath path = plan_cartesian_path(ik(), world.validity_function(), state_at(from), to);
  ASSERT_EQ(path.status, CartesianPathStatus::kSuccess) << path.message;
  ASSERT_GE(path.waypoints.size(), 46u);  // 90 degrees at <= 2
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    const Eigen::Quaterniond a(panda().tip_pose(path.waypoints[i - 1]).linear());
    const Eigen::Quaterniond b(panda().tip_pose(path.waypoints[i]).linear());
    EXPECT_LE(a.angularDistance(b), 2.0 * std::numbers::pi / 180.0 + 1e-6);
    EXPECT_LT((panda().tip_pose(path.waypoints[i]).translation() - from.translation()).norm(), 1e-5);
  }
}

TEST(CartesianPath, TargetOutOfReachFailsPartWay) {
  const CollisionWorld world(panda(), panda_self_collision());
  const Eigen::VectorXd start = state_at(hand_down({0.5, 0.0, 0.3}));
  const CartesianPath path = plan_cartesian_path(ik(), world.validity_function(), start, hand_down({1.4, 0.0, 0.3}));
  EXPECT_EQ(path.status, CartesianPathStatus::kUnreachable) << path.message;
  EXPECT_GT(path.fraction, 0.0);
  EXPECT_LT(path.fraction, 1.0);
  EXPECT_NE(path.message.find("unreachable at"), std::string::npos) << path.message;
  // The waypoints found are kept, all on the line.
  for (const auto& q : path.waypoints) EXPECT_LT(std::abs(panda().tip_pose(q).translation().y()), 1e-5);
}

TEST(CartesianPath, BoxInTheWayFailsNamingIt) {
  CollisionWorld world(panda(), panda_self_collision());
  world.set_objects({{"obstacle",
                      ShapeType::kBox,
                      {0.1, 0.1, 0.02},
                      Pose{Eigen::Vector3d(0.5, 0.0, 0.2), Eigen::Quaterniond::Identity()}}});
  const Eigen::VectorXd start = state_at(hand_down({0.5, 0.0, 0.35}));
  const CartesianPath path = plan_cartesian_path(ik(), world.validity_function(), start, hand_down({0.5, 0.0, 0.12}),
                                                 {}, [&world](const Eigen::VectorXd& q) {
                                                   const auto pair = world.first_collision(q);
                                                   return pair ? pair->first + " with " + pair->second : std::string();
                                                 });
  EXPECT_EQ(path.status, CartesianPathStatus::kCollision) << path.message;
  EXPECT_NE(path.message.find("obstacle"), std::string::npos) << path.message;
  EXPECT_GT(path.fraction, 0.2);
  EXPECT_LT(path.fraction, 0.8);
  for (const auto& q : path.waypoints) EXPECT_FALSE(world.in_collision(q));
}

TEST(CartesianPath, JointJumpBeyondTheThresholdIsRefused) {
  const CollisionWorld world(panda(), panda_self_collision());
  CartesianPathOptions options;
  options.max_joint_jump_rad = 1e-4;  // every 5 mm step moves some joint more than this
  const Eigen::VectorXd start = state_at(hand_down({0.5, 0.0, 0.3}));
  const CartesianPath path =
      plan_cartesian_path(ik(), world.validity_function(), start, hand_down({0.5, 0.0, 0.2}), options);
  EXPECT_EQ(path.status, CartesianPathStatus::kJointJump) << path.message;
  EXPECT_NE(path.message.find("jump"), std::string::npos) << path.message;
}

TEST(CartesianPath, StartInCollisionAndBadInput) {
  CollisionWorld world(panda(), panda_self_collision());
  const Eigen::VectorXd start = state_at(hand_down({0.5, 0.0, 0.3}));
  world.set_objects({{"block",
                      ShapeType::kBox,
                      {0.2, 0.2, 0.2},
                      Pose{Eigen::Vector3d(0.5, 0.0, 0.3), Eigen::Quaterniond::Identity()}}});
  const CartesianPath path = plan_cartesian_path(ik(), world.validity_function(), start, hand_down({0.5, 0.0, 0.2}));
  EXPECT_EQ(path.status, CartesianPathStatus::kCollision);
  EXPECT_EQ(path.fraction, 0.0);
  EXPECT_THROW(
      (void)plan_cartesian_path(ik(), world.validity_function(), Eigen::VectorXd::Zero(3), hand_down({0.5, 0.0, 0.2})),
      InvalidInputError);
}

}  // namespace
}  // namespace showme::planner
