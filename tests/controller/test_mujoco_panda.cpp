// The physics world: the Panda under joint impedance control at 1 kHz in MuJoCo, the Franka Hand
// holding by friction, the objects as free bodies. Gravity compensation holds the arm still, the
// planner's trajectory is tracked closely, a trajectory beyond the torque limits is reported, a
// cup too slippery for the grasping force slips out, a dropped object comes to rest on the table,
// and a pick and place planned by the primitive planner leaves the cup at the relative pose.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>

#include "controller_fixtures.hpp"
#include "showme/controller/mujoco_panda.hpp"
#include "showme/controller/workcell_simulation.hpp"
#include "showme/core/error.hpp"

namespace showme::controller {
namespace {

using std::numbers::pi;
using testing::command;
using testing::far_goal;
using testing::panda;
using testing::panda_context;
using testing::planned_from_ready;
using testing::ready;
using testing::run_reply;
using testing::run_until_idle;
using testing::to_vector;

Eigen::Quaterniond yaw(double angle) { return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())); }

// The base stands at the table frame's origin on a 0.8 x 1.1 m table.
Workcell cell(std::vector<SceneObject> objects, std::vector<ObjectPhysicsKeys> keys = {}) {
  Workcell workcell;
  workcell.table = SceneObject{"table",
                               ShapeType::kBox,
                               {0.8, 1.1, 0.04},
                               Pose{Eigen::Vector3d(0.5, 0.0, -0.02), Eigen::Quaterniond::Identity()}};
  workcell.objects = std::move(objects);
  workcell.physics_keys = std::move(keys);
  return workcell;
}

TEST(MujocoPanda, GravityCompensationAloneHoldsTheArmFor10Seconds) {
  MujocoPanda robot(panda(), cell({}), ready());
  double worst = 0.0;
  for (int k = 0; k < 10000; ++k) {
    robot.step();
    worst = std::max(worst, (robot.positions() - ready()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_NEAR(robot.time_s(), 10.0, 1e-9);
  const PhysicsOutcomes outcomes = robot.physics();
  EXPECT_DOUBLE_EQ(outcomes.time_step_s, 0.001);
  EXPECT_LE(outcomes.peak_torque_fraction, 1.0);
  EXPECT_TRUE(outcomes.contacts.empty()) << outcomes.contacts.front().body_a << " - "
                                         << outcomes.contacts.front().body_b;
  EXPECT_GT(outcomes.real_time_factor, 0.0);
  std::cout << "held within " << worst << " rad for 10 s; real-time factor " << outcomes.real_time_factor << "\n";
}

TEST(MujocoPanda, ThePlannersTrajectoryIsTrackedClosely) {
  MujocoPanda robot(panda(), cell({}), ready());
  const TrajectoryResult accepted = robot.execute(command(7, planned_from_ready()));
  ASSERT_EQ(accepted.outcome, TrajectoryOutcome::kAccepted) << accepted.message;
  double worst = 0.0;
  while (robot.executing()) {
    robot.step();
    worst = std::max(worst, (robot.commanded_positions() - robot.positions()).cwiseAbs().maxCoeff());
  }
  const auto results = robot.take_results();
  ASSERT_EQ(results.size(), 1U);
  EXPECT_EQ(results[0].outcome, TrajectoryOutcome::kSucceeded) << results[0].message;
  const PhysicsOutcomes outcomes = robot.physics();
  ASSERT_EQ(outcomes.trajectories.size(), 1U);
  EXPECT_EQ(outcomes.trajectories[0].id, 7U);
  EXPECT_GT(outcomes.trajectories[0].max_tracking_error_rad, 0.0) << "a real arm lags";
  EXPECT_LT(outcomes.trajectories[0].max_tracking_error_rad, 0.02);
  // Measured before each physics step, so a little above what the step's end shows.
  EXPECT_NEAR(outcomes.trajectories[0].max_tracking_error_rad, worst, 0.3 * worst);
  EXPECT_LE(outcomes.trajectories[0].peak_torque_fraction, 1.0);
  robot.step(500);
  EXPECT_LT((robot.positions() - far_goal()).cwiseAbs().maxCoeff(), 6e-3) << "settles at the goal";
  std::cout << "tracked within " << outcomes.trajectories[0].max_tracking_error_rad << " rad, peak torque "
            << outcomes.trajectories[0].peak_torque_fraction << " of the limit\n";
}

TEST(MujocoPanda, ATrajectoryBeyondTheTorqueLimitsIsReported) {
  // Ready to far_goal at three times the model's velocities and ten times its accelerations, with a validator told to
  // allow them: the torques it takes exceed the limits, and the report says so with the tracking error the saturated
  // arm ran up.
  SimulationOptions options;
  options.tolerances.limit_fraction = 10.0;
  MujocoPanda robot(panda(), cell({}), ready(), options);
  const TrajectoryResult accepted = robot.execute(command(3, testing::timed({ready(), far_goal()}, 3.0, 10.0)));
  ASSERT_EQ(accepted.outcome, TrajectoryOutcome::kAccepted) << accepted.message;
  double worst = 0.0;
  while (robot.executing()) {
    robot.step();
    worst = std::max(worst, (robot.commanded_positions() - robot.positions()).cwiseAbs().maxCoeff());
  }
  const PhysicsOutcomes outcomes = robot.physics();
  ASSERT_EQ(outcomes.trajectories.size(), 1U);
  EXPECT_NEAR(outcomes.trajectories[0].max_tracking_error_rad, worst, 0.3 * worst);
  EXPECT_GT(outcomes.trajectories[0].peak_torque_fraction, 1.0) << "the demand exceeded a limit";
  EXPECT_GT(outcomes.trajectories[0].max_tracking_error_rad, 0.02) << "and the arm fell behind";
  EXPECT_GT(outcomes.peak_torque_fraction, 1.0);
  std::cout << "at 3x the velocities, 10x the accelerations: tracking error "
            << outcomes.trajectories[0].max_tracking_error_rad << " rad, demanded torque "
            << outcomes.trajectories[0].peak_torque_fraction << " of the limit\n";
}

TEST(MujocoPanda, AnObjectDroppedFromTheOpenHandComesToRestOnTheTable) {
  const Eigen::Vector3d tip = panda().tip_pose(ready()).translation();
  const SceneObject block{"block", ShapeType::kBox, {0.03, 0.03, 0.03}, Pose{tip, Eigen::Quaterniond::Identity()}};
  MujocoPanda robot(panda(), cell({block}), ready());
  EXPECT_FALSE(robot.held());
  robot.step(2000);
  const Pose rest = robot.object_poses().at(0).pose;
  EXPECT_NEAR(rest.position.z(), 0.015, 2e-3) << "on the table top";
  EXPECT_LT((rest.position.head<2>() - tip.head<2>()).norm(), 0.05) << "straight below the hand";
  robot.step(200);
  EXPECT_LT((robot.object_poses().at(0).pose.position - rest.position).norm(), 2e-4) << "at rest";
  EXPECT_FALSE(robot.held());
}

// A cup held in the hand (a restored state): the fingers press it with the default 20 N.
MujocoPanda holding_cup(double friction) {
  const SceneObject cup{"cup",
                        ShapeType::kBox,
                        {0.05, 0.04, 0.08},
                        Pose{Eigen::Vector3d(0.5, 0.3, 0.04), Eigen::Quaterniond::Identity()}};
  const Pose in_tip{Eigen::Vector3d(0.0, 0.0, 0.02), Eigen::Quaterniond::Identity()};
  MujocoStart start;
  start.objects = {{"cup", cup.pose}};
  start.held = "cup";
  start.held_in_tip = in_tip;
  SimulationOptions options;
  options.gripper_width = 0.04;
  return MujocoPanda(panda(), cell({cup}, {{"cup", 0.3, friction}}), ready(), options, start);
}

TEST(MujocoPanda, ACupTooSlipperyForTheGraspingForceSlips) {
  // 2 x 0.8 x 20 N of friction hold 0.3 kg; 2 x 0.05 x 20 N = 2 N do not.
  MujocoPanda firm = holding_cup(0.8);
  firm.step(2000);
  EXPECT_EQ(firm.held(), "cup");
  EXPECT_TRUE(firm.physics().slips.empty()) << firm.physics().slips.front().distance_m;

  MujocoPanda slippery = holding_cup(0.05);
  slippery.step(2000);
  const PhysicsOutcomes outcomes = slippery.physics();
  ASSERT_EQ(outcomes.slips.size(), 1U);
  EXPECT_EQ(outcomes.slips[0].object, "cup");
  EXPECT_GT(outcomes.slips[0].distance_m, kSlipDistance);
  const Eigen::Vector3d cup = slippery.object_poses().at(0).pose.position;
  EXPECT_TRUE(!slippery.held() || (cup - slippery.tip_pose().translation()).norm() > 0.03)
      << "the cup is not where the hand is";
}

TEST(MujocoPanda, ASavedStateRestoresTheHeldCup) {
  MujocoPanda robot = holding_cup(0.8);
  robot.step(500);
  SimulationState state;
  state.robot = "panda";
  state.positions.assign(robot.positions().data(), robot.positions().data() + robot.positions().size());
  state.gripper_width = robot.gripper_width();
  state.objects = robot.object_poses();
  ASSERT_TRUE(robot.held_in_tip());
  state.held = robot.held_in_tip()->name;
  state.held_in_tip = robot.held_in_tip()->pose;

  const SceneObject cup{"cup",
                        ShapeType::kBox,
                        {0.05, 0.04, 0.08},
                        Pose{Eigen::Vector3d(0.5, 0.3, 0.04), Eigen::Quaterniond::Identity()}};
  MujocoPanda restored = restore_mujoco(panda(), cell({cup}, {{"cup", 0.3, 0.8}}), state);
  restored.step(500);
  EXPECT_EQ(restored.held(), "cup");
  EXPECT_LT((restored.object_poses().at(0).pose.position - state.objects.at(0).pose.position).norm(), 2e-3);
  EXPECT_TRUE(restored.physics().slips.empty());
  state.objects.push_back({"vase", Pose{}});
  EXPECT_THROW((void)restore_mujoco(panda(), cell({cup}), state), InvalidInputError);
}

TEST(MujocoPanda, TheBundledWorkcellsRestAsTheyAre) {
  // The thin tray turned on the table once flew off it (MuJoCo's box-box collision): every object
  // of the bundled workcells stays where it stands.
  const auto examples = std::filesystem::path(SHOWME_SOURCE_DIR) / "examples" / "cups_on_tray";
  for (const char* name : {"tray_moved", "cups_swapped", "cups_beyond_tray"}) {
    SCOPED_TRACE(name);
    const Workcell workcell = read_workcell_with_scene(examples / "workcells" / (std::string(name) + ".yaml"),
                                                       (examples / "scene.yaml").string());
    MujocoPanda robot(panda(), workcell, initial_positions_of(workcell));
    const auto before = robot.object_poses();
    robot.step(1000);
    const auto after = robot.object_poses();
    for (std::size_t i = 0; i < before.size(); ++i) {
      EXPECT_LT((after[i].pose.position - before[i].pose.position).norm(), 1e-4) << before[i].name;
    }
    EXPECT_LT((robot.positions() - initial_positions_of(workcell)).cwiseAbs().maxCoeff(), 1e-3);
  }
}

// --- Pick and place with the primitive planner -------------------------------------------------

PlanReply plan(const MujocoPanda& robot, const Workcell& workcell, const Primitive& primitive) {
  PlanRequest request;
  request.goal_kind = GoalKind::kPrimitive;
  request.goal_primitive = primitive;
  request.start_positions.assign(robot.positions().data(), robot.positions().data() + robot.positions().size());
  request.start_gripper_width = robot.gripper_width();
  request.scene.push_back(*workcell.table_in_base());
  const auto held = robot.held_in_tip();
  for (const ElementPose& pose : robot.object_poses()) {
    if (held && held->name == pose.name) continue;
    SceneObject object = *workcell.find_object(pose.name);
    object.pose = pose.pose;
    request.scene.push_back(object);
  }
  request.attached_object = held;
  request.time_limit_s = 5.0;
  return planner::plan_request(panda_context(), request);
}
// The reply run as the executive runs it (fingers to within 1 mm of its width), then 0.3 s to settle.
std::string run(MujocoPanda& robot, const PlanReply& reply, bool grasp, std::uint64_t id) {
  std::string problem = run_reply(robot, reply, grasp, id, 1e-3);
  robot.step(300);
  return problem;
}

TEST(MujocoPanda, GraspLiftAndPlaceLeavesTheCupAtTheRelativePose) {
  const SceneObject cup{"cup", ShapeType::kBox, {0.05, 0.04, 0.08}, Pose{Eigen::Vector3d(0.45, 0.18, 0.04), yaw(0.3)}};
  const SceneObject tray{
      "tray", ShapeType::kBox, {0.20, 0.14, 0.02}, Pose{Eigen::Vector3d(0.5, -0.15, 0.01), yaw(-0.2)}};
  const Pose relative{Eigen::Vector3d(0.03, -0.01, 0.01 + 0.04), yaw(0.6)};
  const Workcell workcell = cell({cup, tray});
  MujocoPanda robot(panda(), workcell, ready());
  robot.step(200);  // the objects settle on the table

  std::string problem =
      run(robot, plan(robot, workcell, {PrimitiveType::kMoveTo, "", "cup", std::nullopt, {}}), false, 1);
  ASSERT_EQ(problem, "") << "move_to(cup)";
  problem = run(robot, plan(robot, workcell, {PrimitiveType::kGrasp, "cup", "", std::nullopt, {}}), true, 2);
  ASSERT_EQ(problem, "") << "grasp(cup)";
  ASSERT_EQ(robot.held(), "cup");
  problem = run(robot, plan(robot, workcell, {PrimitiveType::kMoveTo, "cup", "tray", relative, {}}), false, 3);
  ASSERT_EQ(problem, "") << "move_to(cup, tray)";
  ASSERT_EQ(robot.held(), "cup");
  problem = run(robot, plan(robot, workcell, {PrimitiveType::kRelease, "cup", "", std::nullopt, {}}), false, 4);
  ASSERT_EQ(problem, "") << "release(cup)";
  EXPECT_FALSE(robot.held());
  problem = run(robot, plan(robot, workcell, {PrimitiveType::kMoveAway, "cup", "", std::nullopt, {}}), false, 5);
  ASSERT_EQ(problem, "") << "move_away(cup)";
  robot.step(500);

  const auto poses = robot.object_poses();
  const Pose final_pose = poses.at(0).pose;
  const Pose asked = poses.at(1).pose * relative;
  const double position_error = (final_pose.position - asked.position).norm();
  const double angle_error = final_pose.orientation.angularDistance(asked.orientation);
  EXPECT_LT(position_error, 0.01);
  EXPECT_LT(angle_error, 5.0 * pi / 180.0);
  const PhysicsOutcomes outcomes = robot.physics();
  EXPECT_TRUE(outcomes.slips.empty());
  EXPECT_LE(outcomes.peak_torque_fraction, 1.0);
  for (const auto& contact : outcomes.contacts) {
    std::cout << "contact at " << contact.time_s << " s: " << contact.body_a << " - " << contact.body_b << "\n";
  }
  std::cout << "cup placed " << position_error * 1000 << " mm and " << angle_error * 180 / pi
            << " deg from pose(tray) * relative; peak torque " << outcomes.peak_torque_fraction << "\n";
}

}  // namespace
}  // namespace showme::controller
