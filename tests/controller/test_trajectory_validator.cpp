// The controller's gate (docs/controller.md): the planner's trajectories pass; every kind of bad trajectory
// is refused with its own fault and a message naming the sample and the joint — trajectories that
// really break a limit (timed under raised limits), ones whose declared velocities or
// accelerations lie about their positions, a start away from the arm or moving, NaNs, names.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <utility>

#include "controller_fixtures.hpp"
#include "showme/controller/trajectory_validator.hpp"
#include "showme/core/error.hpp"

namespace showme::controller {
namespace {

using testing::panda;
using testing::planned_from_ready;
using testing::ready;
using testing::timed;

const Eigen::VectorXd kAtRest = Eigen::VectorXd::Zero(7);

TrajectoryCheck check(const JointTrajectory& trajectory, const Eigen::VectorXd& at = ready(),
                      const Eigen::VectorXd& moving = kAtRest) {
  static const TrajectoryValidator validator(panda());
  return validator.check(trajectory, at, moving);
}

// A short straight joint motion from the ready pose: joint 2 (index 1) and joint 4 (index 3).
Eigen::VectorXd moved(double by) {
  Eigen::VectorXd q = ready();
  q[1] += by;
  q[3] += by;
  return q;
}

void expect_refused(const TrajectoryCheck& result, TrajectoryFault fault, const std::string& sample,
                    const std::string& joint) {
  EXPECT_FALSE(result.accepted());
  EXPECT_EQ(result.fault, fault) << fault_name(result.fault) << ": " << result.message;
  if (!sample.empty()) {
    EXPECT_NE(result.message.find(sample), std::string::npos) << result.message;
  }
  if (!joint.empty()) {
    EXPECT_NE(result.message.find(joint), std::string::npos) << result.message;
  }
}

TEST(TrajectoryValidator, AcceptsThePlannersTrajectories) {
  const JointTrajectory& trajectory = planned_from_ready();
  ASSERT_GT(trajectory.points.size(), 100u);
  const TrajectoryCheck result = check(trajectory);
  EXPECT_TRUE(result.accepted()) << result.message;
  EXPECT_TRUE(check(timed({ready(), moved(0.3), moved(-0.2)})).accepted());
  // The primitive planner's grasp(o): one point, the start.
  JointTrajectory still = trajectory;
  still.points.resize(1);
  EXPECT_TRUE(check(still).accepted()) << check(still).message;
  // Within the start tolerance of the current state.
  Eigen::VectorXd near = ready();
  near[2] += 0.0009;
  EXPECT_TRUE(check(trajectory, near).accepted());
}

TEST(TrajectoryValidator, RefusesOverVelocity) {
  // Timed with twice the velocity limits (and ten times the accelerations, to reach them).
  const JointTrajectory fast = timed({ready(), moved(0.9)}, 2.0, 10.0);
  expect_refused(check(fast), TrajectoryFault::kVelocityLimit, "sample ", "panda_joint2");
  EXPECT_NE(check(fast).message.find("velocity"), std::string::npos);
}

TEST(TrajectoryValidator, RefusesOverAcceleration) {
  const JointTrajectory hard = timed({ready(), moved(0.2)}, 1.0, 2.0);
  expect_refused(check(hard), TrajectoryFault::kAccelerationLimit, "sample ", "panda_joint");
}

TEST(TrajectoryValidator, RefusesAPositionOutsideTheLimits) {
  // Joint 1 driven 0.05 rad past its upper limit, within velocity and acceleration limits.
  Eigen::VectorXd start = ready();
  start[0] = panda().limits()[0].upper - 0.2;
  Eigen::VectorXd beyond = start;
  beyond[0] = panda().limits()[0].upper + 0.05;
  const TrajectoryCheck result = check(timed({start, beyond}), start);
  expect_refused(result, TrajectoryFault::kPositionLimit, "sample ", "panda_joint1");
  EXPECT_EQ(result.message.find("sample 0 "), std::string::npos)
      << "the start is within the limits: " << result.message;
}

TEST(TrajectoryValidator, RefusesStepsFasterThanTheLimitWhateverTheVelocitiesSay) {
  // One sample's position jumps 0.05 rad (50 rad/s between 1 ms samples); velocities untouched.
  JointTrajectory spike = planned_from_ready();
  const std::size_t k = spike.points.size() / 2;
  spike.points[k].positions[4] += 0.05;
  expect_refused(check(spike), TrajectoryFault::kStepTooFast, "sample " + std::to_string(k) + " ", "panda_joint5");

  // Really twice as fast, its declared velocities and accelerations clamped to the limits.
  JointTrajectory lying = timed({ready(), moved(0.9)}, 2.0, 10.0);
  for (auto& point : lying.points) {
    for (std::size_t j = 0; j < 7; ++j) {
      const double limit = panda().limits()[j].velocity;
      point.velocities[j] = std::clamp(point.velocities[j], -limit, limit);
      const double hardest = panda().limits()[j].acceleration;
      point.accelerations[j] = std::clamp(point.accelerations[j], -hardest, hardest);
    }
  }
  expect_refused(check(lying), TrajectoryFault::kStepTooFast, "sample ", "panda_joint");
}

TEST(TrajectoryValidator, RefusesStepsAcceleratingFasterThanTheLimitWhateverTheAccelerationsSay) {
  JointTrajectory lying = timed({ready(), moved(0.2)}, 1.0, 2.0);
  for (auto& point : lying.points) {
    for (std::size_t j = 0; j < 7; ++j) {
      const double limit = panda().limits()[j].acceleration;
      point.accelerations[j] = std::clamp(point.accelerations[j], -limit, limit);
    }
  }
  expect_refused(check(lying), TrajectoryFault::kStepAcceleration, "sample ", "panda_joint");
}

TEST(TrajectoryValidator, RefusesVelocitiesThatDisagreeWithThePositions) {
  // Declared at rest throughout while the positions move.
  JointTrajectory still_velocities = planned_from_ready();
  for (auto& point : still_velocities.points) std::fill(point.velocities.begin(), point.velocities.end(), 0.0);
  expect_refused(check(still_velocities), TrajectoryFault::kVelocityMismatch, "sample ", "panda_joint");
}

TEST(TrajectoryValidator, RefusesAStartAwayFromTheCurrentState) {
  Eigen::VectorXd elsewhere = ready();
  elsewhere[2] += 0.01;
  expect_refused(check(planned_from_ready(), elsewhere), TrajectoryFault::kStartAway, "sample 0 ", "panda_joint3");
}

TEST(TrajectoryValidator, RefusesAStartOrEndThatIsNotAtRest) {
  // The planner's trajectory from its 300th sample: it starts moving, from where the arm is.
  const JointTrajectory& full = planned_from_ready();
  JointTrajectory tail;
  tail.joint_names = full.joint_names;
  tail.points.assign(full.points.begin() + 300, full.points.end());
  for (auto& point : tail.points) point.time_from_start -= full.points[300].time_from_start;
  expect_refused(check(tail, testing::to_vector(tail.points.front().positions)), TrajectoryFault::kStartMoving,
                 "sample 0 ", "panda_joint");

  JointTrajectory head = full;
  head.points.resize(head.points.size() - 300);
  expect_refused(check(head), TrajectoryFault::kEndMoving, "sample " + std::to_string(head.points.size() - 1) + " ",
                 "panda_joint");

  // The arm itself moving.
  Eigen::VectorXd moving = kAtRest;
  moving[6] = 0.2;
  expect_refused(check(full, ready(), moving), TrajectoryFault::kArmMoving, "", "panda_joint7");
}

TEST(TrajectoryValidator, RefusesNonFiniteValues) {
  JointTrajectory nan = planned_from_ready();
  nan.points[42].positions[5] = std::numeric_limits<double>::quiet_NaN();
  expect_refused(check(nan), TrajectoryFault::kNonFinite, "sample 42 ", "panda_joint6");
  JointTrajectory inf = planned_from_ready();
  inf.points[7].accelerations[0] = std::numeric_limits<double>::infinity();
  expect_refused(check(inf), TrajectoryFault::kNonFinite, "sample 7 ", "panda_joint1");
  JointTrajectory nan_time = planned_from_ready();
  nan_time.points[3].time_from_start = std::numeric_limits<double>::quiet_NaN();
  expect_refused(check(nan_time), TrajectoryFault::kNonFinite, "sample 3", "");
}

TEST(TrajectoryValidator, RefusesWrongJointNamesSizesAndTimes) {
  JointTrajectory swapped = planned_from_ready();
  std::swap(swapped.joint_names[1], swapped.joint_names[2]);
  expect_refused(check(swapped), TrajectoryFault::kJointNames, "", "'panda_joint3', expected 'panda_joint2'");
  JointTrajectory missing = planned_from_ready();
  missing.joint_names.pop_back();
  expect_refused(check(missing), TrajectoryFault::kJointNames, "", "6 joints");
  JointTrajectory renamed = planned_from_ready();
  renamed.joint_names[0] = "elbow";
  expect_refused(check(renamed), TrajectoryFault::kJointNames, "", "'elbow'");

  JointTrajectory short_point = planned_from_ready();
  short_point.points[10].velocities.pop_back();
  expect_refused(check(short_point), TrajectoryFault::kSizes, "sample 10 ", "");

  JointTrajectory repeated = planned_from_ready();
  repeated.points[20].time_from_start = repeated.points[19].time_from_start;
  expect_refused(check(repeated), TrajectoryFault::kTime, "sample 20 ", "");

  expect_refused(check(JointTrajectory{panda().joint_names(), {}}), TrajectoryFault::kEmpty, "", "");
}

TEST(TrajectoryValidator, EveryFaultHasItsOwnMessage) {
  JointTrajectory nan = planned_from_ready();
  nan.points[1].positions[0] = std::numeric_limits<double>::quiet_NaN();
  JointTrajectory swapped = planned_from_ready();
  std::swap(swapped.joint_names[0], swapped.joint_names[1]);
  JointTrajectory spike = planned_from_ready();
  spike.points[50].positions[0] += 0.05;
  Eigen::VectorXd elsewhere = ready();
  elsewhere[0] += 0.01;
  Eigen::VectorXd start = ready();
  start[0] = panda().limits()[0].upper - 0.2;
  Eigen::VectorXd beyond = start;
  beyond[0] = panda().limits()[0].upper + 0.05;
  JointTrajectory lying_acceleration = timed({ready(), moved(0.2)}, 1.0, 2.0);
  for (auto& point : lying_acceleration.points) std::fill(point.accelerations.begin(), point.accelerations.end(), 0.0);
  JointTrajectory still_velocities = planned_from_ready();
  for (auto& point : still_velocities.points) std::fill(point.velocities.begin(), point.velocities.end(), 0.0);
  const JointTrajectory& full = planned_from_ready();
  JointTrajectory head = full;
  head.points.resize(head.points.size() - 300);
  Eigen::VectorXd moving = kAtRest;
  moving[6] = 0.2;
  const std::vector<TrajectoryCheck> refusals{check(timed({ready(), moved(0.9)}, 2.0, 10.0)),
                                              check(timed({ready(), moved(0.2)}, 1.0, 2.0)),
                                              check(timed({start, beyond}), start),
                                              check(spike),
                                              check(planned_from_ready(), elsewhere),
                                              check(nan),
                                              check(swapped),
                                              check(lying_acceleration),
                                              check(still_velocities),
                                              check(head),
                                              check(full, ready(), moving)};
  std::set<TrajectoryFault> faults;
  std::set<std::string> messages;
  for (const auto& refusal : refusals) {
    EXPECT_FALSE(refusal.accepted());
    EXPECT_FALSE(refusal.message.empty());
    std::cout << fault_name(refusal.fault) << ": " << refusal.message << "\n";
    faults.insert(refusal.fault);
    messages.insert(refusal.message);
  }
  EXPECT_EQ(faults.size(), refusals.size());
  EXPECT_EQ(messages.size(), refusals.size());
}

TEST(TrajectoryValidator, ThrowsForAMalformedCurrentStateOrTolerance) {
  EXPECT_THROW((void)check(planned_from_ready(), Eigen::VectorXd::Zero(6)), InvalidInputError);
  ValidationTolerances bad;
  bad.limit_fraction = -0.1;
  EXPECT_THROW(TrajectoryValidator(panda(), bad), InvalidInputError);
}

}  // namespace
}  // namespace showme::controller
