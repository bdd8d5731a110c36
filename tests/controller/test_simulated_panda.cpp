// The simulated Panda stepped at 1 kHz: the planner's trajectory followed sample by sample to its
// end, refusals that leave the arm still, pre-emption and stop, the fingers' motion and grasp,
// and a pick and place planned by the primitive planner from the simulation's own state that
// leaves the box at the demonstrated relative pose (issue 8, acceptance 1's 1 cm / 5°).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <stdexcept>

#include "controller_fixtures.hpp"
#include "showme/controller/simulated_panda.hpp"
#include "showme/core/error.hpp"

namespace showme::controller {
namespace {

using std::numbers::pi;
using testing::command;
using testing::far_goal;
using testing::open_hand;
using testing::panda;
using testing::panda_context;
using testing::planned_from_ready;
using testing::ready;
using testing::run_reply;
using testing::run_until_idle;
using testing::to_vector;

TEST(SimulatedPanda, ThePlannersTrajectoryRunsToItsEndSampleBySample) {
  SimulatedPanda robot(panda(), ready());
  const JointTrajectory& trajectory = planned_from_ready();
  const TrajectoryResult accepted = robot.execute(command(7, trajectory));
  ASSERT_EQ(accepted.outcome, TrajectoryOutcome::kAccepted) << accepted.message;
  EXPECT_EQ(accepted.id, 7u);
  EXPECT_EQ(accepted.robot, "panda");

  const auto& points = trajectory.points;
  double worst = 0.0;
  double worst_velocity = 0.0;
  std::size_t ticks = 0;
  while (robot.executing() && ticks < points.size() + 10) {
    robot.step();
    ++ticks;
    if (ticks < points.size() - 1) {
      // The ticks land on the 1 ms samples.
      worst = std::max(worst, (robot.positions() - to_vector(points[ticks].positions)).cwiseAbs().maxCoeff());
      worst_velocity =
          std::max(worst_velocity, (robot.velocities() - to_vector(points[ticks].velocities)).cwiseAbs().maxCoeff());
      const auto progress = robot.progress();
      ASSERT_TRUE(progress);
      EXPECT_EQ(progress->id, 7u);
      EXPECT_NEAR(progress->elapsed_s, static_cast<double>(ticks) * kControlPeriod, 1e-12);
    }
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_velocity, 1e-9);
  // Samples at 0, 1, ..., n-2 ms and the last at the duration (at most 1 ms later): n-1 ticks.
  EXPECT_EQ(ticks, points.size() - 1);
  EXPECT_FALSE(robot.executing());
  EXPECT_EQ(robot.positions(), to_vector(points.back().positions)) << "exactly the last sample";
  EXPECT_LT(robot.velocities().cwiseAbs().maxCoeff(), 1e-12);
  const auto results = robot.take_results();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].id, 7u);
  EXPECT_EQ(results[0].outcome, TrajectoryOutcome::kSucceeded) << results[0].message;
  EXPECT_TRUE(robot.take_results().empty()) << "taken once";
  const JointState state = robot.joint_state();
  EXPECT_EQ(state.names, panda().joint_names());
  EXPECT_EQ(to_vector(state.positions), robot.positions());
  EXPECT_NEAR(state.time_s, static_cast<double>(ticks) * kControlPeriod, 1e-12);
  EXPECT_DOUBLE_EQ(state.gripper_width, open_hand());

  // And back: planned from where the arm is now.
  const JointTrajectory back = testing::planned(robot.positions(), ready());
  ASSERT_EQ(robot.execute(command(8, back)).outcome, TrajectoryOutcome::kAccepted);
  run_until_idle(robot);
  EXPECT_EQ(robot.positions(), to_vector(back.points.back().positions));
  ASSERT_EQ(robot.take_results().size(), 1u);
}

// The controller must take whatever the planner sends: 20 random goals in a row, each planned
// from where the arm stopped, all accepted and executed to their last sample.
TEST(SimulatedPanda, AcceptsAndCompletesAChainOfPlannedMotions) {
  std::mt19937_64 rng(8);
  SimulatedPanda robot(panda(), ready());
  int executed = 0;
  std::size_t samples = 0;
  for (int attempt = 0; executed < 20 && attempt < 200; ++attempt) {
    Eigen::VectorXd goal(7);
    for (std::size_t j = 0; j < 7; ++j) {
      std::uniform_real_distribution<double> u(panda().limits()[j].lower, panda().limits()[j].upper);
      goal[static_cast<Eigen::Index>(j)] = u(rng);
    }
    JointTrajectory trajectory;
    try {
      trajectory = testing::planned(robot.positions(), goal);
    } catch (const std::runtime_error&) {
      continue;  // a goal in self-collision: drawn again
    }
    const TrajectoryResult accepted = robot.execute(command(static_cast<std::uint64_t>(attempt), trajectory));
    ASSERT_EQ(accepted.outcome, TrajectoryOutcome::kAccepted) << "goal " << executed << ": " << accepted.message;
    run_until_idle(robot);
    const auto results = robot.take_results();
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].outcome, TrajectoryOutcome::kSucceeded) << results[0].message;
    EXPECT_EQ(robot.positions(), to_vector(trajectory.points.back().positions));
    samples += trajectory.points.size();
    ++executed;
  }
  EXPECT_EQ(executed, 20);
  std::cout << executed << " planned motions, " << samples << " samples, executed in " << robot.ticks() << " ticks\n";
}

TEST(SimulatedPanda, ARefusedTrajectoryLeavesTheArmStill) {
  Eigen::VectorXd elsewhere = ready();
  elsewhere[0] += 0.05;
  SimulatedPanda robot(panda(), elsewhere);
  const TrajectoryResult refused = robot.execute(command(1, planned_from_ready()));
  EXPECT_EQ(refused.outcome, TrajectoryOutcome::kRejected);
  EXPECT_NE(refused.message.find("from the current"), std::string::npos) << refused.message;
  EXPECT_NE(refused.message.find("panda_joint1"), std::string::npos) << refused.message;
  robot.step(100);
  EXPECT_EQ(robot.positions(), elsewhere);
  EXPECT_TRUE(robot.take_results().empty());

  TrajectoryCommand other_robot = command(2, planned_from_ready());
  other_robot.robot = "fr3";
  EXPECT_EQ(robot.execute(other_robot).outcome, TrajectoryOutcome::kRejected);
}

TEST(SimulatedPanda, ANewCommandPreemptsAndStopAborts) {
  SimulatedPanda robot(panda(), ready());
  ASSERT_EQ(robot.execute(command(1, planned_from_ready())).outcome, TrajectoryOutcome::kAccepted);
  robot.step(200);
  const Eigen::VectorXd halfway = robot.positions();
  EXPECT_GT((halfway - ready()).norm(), 0.01);
  // The same trajectory again starts at the ready pose, which the arm has left.
  const TrajectoryResult second = robot.execute(command(2, planned_from_ready()));
  EXPECT_EQ(second.outcome, TrajectoryOutcome::kRejected);
  auto results = robot.take_results();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].id, 1u);
  EXPECT_EQ(results[0].outcome, TrajectoryOutcome::kAborted);
  EXPECT_NE(results[0].message.find("pre-empted by trajectory 2"), std::string::npos) << results[0].message;
  robot.step(50);
  EXPECT_EQ(robot.positions(), halfway) << "halted where it was pre-empted";
  EXPECT_EQ(robot.velocities(), Eigen::VectorXd::Zero(7));

  // From the halt, a new plan runs; stop() aborts it.
  ASSERT_EQ(robot.execute(command(3, testing::planned(halfway, far_goal()))).outcome, TrajectoryOutcome::kAccepted);
  robot.step(100);
  robot.stop("operator");
  results = robot.take_results();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].id, 3u);
  EXPECT_EQ(results[0].outcome, TrajectoryOutcome::kAborted);
  EXPECT_NE(results[0].message.find("stopped: operator"), std::string::npos) << results[0].message;
  EXPECT_FALSE(robot.executing());
  EXPECT_FALSE(robot.progress());
}

TEST(SimulatedPanda, AOnePointTrajectorySucceedsAtTheFirstTick) {
  SimulatedPanda robot(panda(), ready());
  JointTrajectory still = planned_from_ready();
  still.points.resize(1);
  ASSERT_EQ(robot.execute(command(4, still)).outcome, TrajectoryOutcome::kAccepted);
  robot.step();
  const auto results = robot.take_results();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].outcome, TrajectoryOutcome::kSucceeded);
  EXPECT_EQ(robot.positions(), ready());
}

TEST(SimulatedPanda, TheFingersMoveAtTheCommandedSpeed) {
  SimulatedPanda robot(panda(), ready());
  const GripperResult accepted = robot.move_gripper({"panda", 1, GripperAction::kMove, 0.04, 0.1, 20.0});
  ASSERT_EQ(accepted.outcome, TrajectoryOutcome::kAccepted) << accepted.message;
  robot.step(200);
  EXPECT_NEAR(robot.gripper_width(), 0.06, 1e-9) << "0.1 m/s for 0.2 s";
  EXPECT_TRUE(robot.gripper_moving());
  const std::size_t rest = run_until_idle(robot);
  EXPECT_GE(rest, 199u);
  EXPECT_LE(rest, 201u);
  EXPECT_DOUBLE_EQ(robot.gripper_width(), 0.04);
  auto results = robot.take_gripper_results();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].outcome, TrajectoryOutcome::kSucceeded) << results[0].message;

  // A grasp with nothing between the fingers closes them fully and fails.
  ASSERT_EQ(robot.move_gripper({"panda", 2, GripperAction::kGrasp, 0.03, 0.1, 20.0}).outcome,
            TrajectoryOutcome::kAccepted);
  run_until_idle(robot);
  EXPECT_DOUBLE_EQ(robot.gripper_width(), 0.0);
  results = robot.take_gripper_results();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].outcome, TrajectoryOutcome::kAborted);
  EXPECT_NE(results[0].message.find("closed on nothing"), std::string::npos) << results[0].message;

  EXPECT_EQ(robot.move_gripper({"panda", 3, GripperAction::kMove, 0.09, 0.1, 20.0}).outcome,
            TrajectoryOutcome::kRejected);
  EXPECT_EQ(robot.move_gripper({"panda", 4, GripperAction::kMove, 0.05, 0.0, 20.0}).outcome,
            TrajectoryOutcome::kRejected);
  EXPECT_EQ(robot.move_gripper({"panda", 5, GripperAction::kMove, std::nan(""), 0.1, 20.0}).outcome,
            TrajectoryOutcome::kRejected);
}

TEST(SimulatedPanda, TheFingersStopOnAnObjectAndLetItGo) {
  // A 3 cm cube held up between the open fingers at the ready pose (the tool about 0.48 m up).
  const Eigen::Isometry3d tip = panda().tip_pose(ready());
  const SceneObject cube{"cube", ShapeType::kBox, {0.03, 0.03, 0.03}, Pose::from_isometry(tip)};
  SimulatedPanda robot(panda(), ready(), SimulatedWorld({cube}));
  // A move closing past it is blocked there, with the cube held.
  ASSERT_EQ(robot.move_gripper({"panda", 1, GripperAction::kMove, 0.01, 0.1, 20.0}).outcome,
            TrajectoryOutcome::kAccepted);
  run_until_idle(robot);
  auto results = robot.take_gripper_results();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].outcome, TrajectoryOutcome::kAborted);
  EXPECT_NE(results[0].message.find("blocked by 'cube'"), std::string::npos) << results[0].message;
  EXPECT_NEAR(robot.gripper_width(), 0.03, 1e-12);
  EXPECT_EQ(robot.world().held(), "cube");
  // A grasp expecting 5 cm finds 3 cm: more than 5 mm off.
  ASSERT_EQ(robot.move_gripper({"panda", 2, GripperAction::kGrasp, 0.05, 0.1, 20.0}).outcome,
            TrajectoryOutcome::kAccepted);
  run_until_idle(robot);
  results = robot.take_gripper_results();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].outcome, TrajectoryOutcome::kAborted);
  EXPECT_NE(results[0].message.find("expected 0.0500"), std::string::npos) << results[0].message;
  // Opening lets it go in the air: it drops onto the table (top at z = 0), straight down.
  ASSERT_EQ(robot.move_gripper({"panda", 3, GripperAction::kMove, open_hand(), 0.1, 20.0}).outcome,
            TrajectoryOutcome::kAccepted);
  run_until_idle(robot);
  EXPECT_FALSE(robot.world().held());
  const Pose dropped = robot.world().object("cube").pose;
  EXPECT_NEAR(dropped.position.x(), tip.translation().x(), 1e-12);
  EXPECT_NEAR(dropped.position.y(), tip.translation().y(), 1e-12);
  EXPECT_GT(tip.translation().z(), 0.3);
  const double half_height = 0.5 * 0.03 * tip.linear().row(2).cwiseAbs().sum();  // half its extent along z
  EXPECT_NEAR(dropped.position.z(), half_height, 1e-9);
}

TEST(SimulatedPanda, RefusesABadInitialState) {
  Eigen::VectorXd outside = ready();
  outside[3] = 0.5;  // joint 4's upper limit is -0.0698
  EXPECT_THROW(SimulatedPanda(panda(), outside), InvalidInputError);
  EXPECT_THROW(SimulatedPanda(panda(), Eigen::VectorXd::Zero(6)), InvalidInputError);
  SimulationOptions wide;
  wide.gripper_width = 0.1;
  EXPECT_THROW(SimulatedPanda(panda(), ready(), SimulatedWorld{}, wide), InvalidInputError);
}

// --- Pick and place with the primitive planner -------------------------------------------------

Eigen::Quaterniond yaw(double angle) { return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())); }

// The table the boxes stand on: its top is the base's z = 0.
SceneObject table() {
  return {"table",
          ShapeType::kBox,
          {0.8, 1.1, 0.04},
          Pose{Eigen::Vector3d(0.5, 0.0, -0.02), Eigen::Quaterniond::Identity()}};
}

// One primitive planned from the simulation's own state: the arm's positions and fingers, the
// free objects as the scene (with the table), the held object in the tip frame.
PlanReply plan(const SimulatedPanda& robot, const Primitive& primitive) {
  PlanRequest request;
  request.goal_kind = GoalKind::kPrimitive;
  request.goal_primitive = primitive;
  request.start_positions.assign(robot.positions().data(), robot.positions().data() + robot.positions().size());
  request.start_gripper_width = robot.gripper_width();
  request.scene = robot.world().free_objects();
  request.scene.insert(request.scene.begin(), table());
  request.attached_object = robot.world().held_in_tip();
  request.time_limit_s = 5.0;
  return planner::plan_request(panda_context(), request);
}

std::string run(SimulatedPanda& robot, const PlanReply& reply, bool grasp, std::uint64_t id) {
  return run_reply(robot, reply, grasp, id, 1e-9);
}

struct Arrangement {
  Pose cup;
  Pose tray;
};

TEST(SimulatedPanda, PickAndPlaceLeavesTheBoxAtTheRelativePose) {
  // A cup (5 x 4 x 8 cm) and a flat tray (20 x 14 x 2 cm) on the table, in three arrangements;
  // the cup goes onto the tray, 3 cm off its centre, turned 0.6 rad relative to it.
  const std::vector<Arrangement> arrangements{
      {Pose{Eigen::Vector3d(0.45, 0.18, 0.04), yaw(0.3)}, Pose{Eigen::Vector3d(0.5, -0.15, 0.01), yaw(-0.2)}},
      {Pose{Eigen::Vector3d(0.55, -0.2, 0.04), yaw(-0.5)}, Pose{Eigen::Vector3d(0.45, 0.15, 0.01), yaw(0.4)}},
      {Pose{Eigen::Vector3d(0.35, 0.0, 0.04), yaw(1.0)}, Pose{Eigen::Vector3d(0.6, 0.1, 0.01), yaw(0.0)}}};
  const Pose relative{Eigen::Vector3d(0.03, -0.01, 0.01 + 0.04), yaw(0.6)};
  for (std::size_t a = 0; a < arrangements.size(); ++a) {
    SCOPED_TRACE("arrangement " + std::to_string(a));
    const SceneObject cup{"cup", ShapeType::kBox, {0.05, 0.04, 0.08}, arrangements[a].cup};
    const SceneObject tray{"tray", ShapeType::kBox, {0.20, 0.14, 0.02}, arrangements[a].tray};
    SimulatedPanda robot(panda(), ready(), SimulatedWorld({cup, tray}));

    std::string problem = run(robot, plan(robot, {PrimitiveType::kMoveTo, "", "cup", std::nullopt, {}}), false, 1);
    ASSERT_EQ(problem, "") << "move_to(cup)";
    EXPECT_EQ(robot.world().object("cup").pose, cup.pose) << "the approach does not touch it";
    EXPECT_FALSE(robot.world().held());

    const PlanReply grasp = plan(robot, {PrimitiveType::kGrasp, "cup", "", std::nullopt, {}});
    problem = run(robot, grasp, true, 2);
    ASSERT_EQ(problem, "") << "grasp(cup)";
    ASSERT_EQ(robot.world().held(), "cup");
    EXPECT_NEAR(robot.gripper_width(), grasp.gripper_width, 1e-9) << "the fingers stop at the cup's width across them";

    const Eigen::Isometry3d lifted_from = robot.tip_pose();
    problem = run(robot, plan(robot, {PrimitiveType::kMoveTo, "cup", "tray", relative, {}}), false, 3);
    ASSERT_EQ(problem, "") << "move_to(cup, tray)";
    EXPECT_GT((robot.tip_pose().translation() - lifted_from.translation()).norm(), 0.2) << "the hand carried it";
    ASSERT_EQ(robot.world().held(), "cup");
    const Eigen::Isometry3d in_hand = robot.tip_pose().inverse() * robot.world().object("cup").pose.to_isometry();
    EXPECT_LT((in_hand.translation() - robot.world().held_in_tip()->pose.position).norm(), 1e-9) << "moved with FK";

    problem = run(robot, plan(robot, {PrimitiveType::kRelease, "cup", "", std::nullopt, {}}), false, 4);
    ASSERT_EQ(problem, "") << "release(cup)";
    EXPECT_FALSE(robot.world().held());
    problem = run(robot, plan(robot, {PrimitiveType::kMoveAway, "cup", "", std::nullopt, {}}), false, 5);
    ASSERT_EQ(problem, "") << "move_away(cup)";

    const Pose final_pose = robot.world().object("cup").pose;
    const Pose asked = robot.world().object("tray").pose * relative;
    const double position_error = (final_pose.position - asked.position).norm();
    const double angle_error = final_pose.orientation.angularDistance(asked.orientation);
    EXPECT_LT(position_error, 0.01);
    EXPECT_LT(angle_error, 5.0 * pi / 180.0);
    EXPECT_EQ(robot.world().object("tray").pose, tray.pose) << "the tray never moved";
    EXPECT_LT((robot.positions() - ready()).cwiseAbs().maxCoeff(), 1e-9) << "move_away ends at the ready pose";
    std::cout << "arrangement " << a << ": cup placed " << position_error * 1000 << " mm and " << angle_error * 180 / pi
              << " deg from pose(tray) * relative after " << robot.ticks() << " ticks (" << robot.time_s()
              << " s simulated)\n";
  }
}

}  // namespace
}  // namespace showme::controller
