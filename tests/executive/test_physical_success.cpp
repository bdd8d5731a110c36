// The executive's success is physical success: a node whose held object slipped in the hand, or
// is no longer between the fingers after a motion that carried it, fails with the reason. In
// MuJoCo a cup too slippery for the grasping force slips on its own; a robot in front of the
// simulated cell makes the world's report say so in the cases MuJoCo would not produce on cue.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <utility>
#include <vector>

#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/executive/simulated_cell.hpp"
#include "showme/executive/task_executor.hpp"
#include "showme/planner/planning_context.hpp"

namespace showme::executive {
namespace {

const std::filesystem::path kDemonstration = std::filesystem::path(SHOWME_EXAMPLES_DIR) / "cups_on_tray";

const planner::PlanningContext& planning() {
  static const planner::PlanningContext context(planner::RobotModel::panda());
  return context;
}

const TaskPlan& cups_on_tray_plan() {
  static const TaskPlan plan = [] {
    const SceneDescription scene = read_scene_description(kDemonstration / "scene.yaml");
    const PoseStream poses = read_pose_stream(kDemonstration / "poses.csv");
    return analysis::analyze_demonstration(poses, "poses.csv", scene, analysis::AnalysisParameters{}).task_plan;
  }();
  return plan;
}

Workcell tray_moved() {
  const SceneDescription scene = read_scene_description(kDemonstration / "scene.yaml");
  return read_workcell(kDemonstration / "workcells" / "tray_moved.yaml", &scene);
}

// Node ids in pre-order: 2 move_to(cup_1), 3 grasp(cup_1), 4 move_to(tray), 5 release(cup_1).
constexpr std::uint32_t kMoveToTray = 4;
// The trajectories: move_to(cup_1)'s, grasp(cup_1)'s one point, then move_to(tray)'s.
constexpr int kCarryingTrajectory = 3;

// The simulated cell, whose report of the hand after the carrying trajectory `change` alters.
class PhysicalRobot final : public RobotClient {
 public:
  PhysicalRobot(SimulatedCell& cell, std::function<void(HandReport&)> change)
      : cell_(cell), change_(std::move(change)) {}

  std::optional<JointState> joint_state(std::chrono::milliseconds timeout) override {
    return cell_.joint_state(timeout);
  }
  CommandOutcome execute(const JointTrajectory& trajectory, std::chrono::milliseconds deadline) override {
    CommandOutcome outcome = cell_.execute(trajectory, deadline);
    outcomes.push_back(outcome);
    if (++trajectories_ == kCarryingTrajectory && outcome.hand) change_(*outcome.hand);
    return outcome;
  }
  CommandOutcome move_gripper(GripperAction action, double width, double speed, double force,
                              std::chrono::milliseconds deadline) override {
    CommandOutcome outcome = cell_.move_gripper(action, width, speed, force, deadline);
    outcomes.push_back(outcome);
    return outcome;
  }

  std::vector<CommandOutcome> outcomes;  // as the cell reported them

 private:
  SimulatedCell& cell_;
  std::function<void(HandReport&)> change_;
  int trajectories_{0};
};

ExecutionReport run_with(PhysicalRobot& robot, SimulatedCell& simulation, const Workcell& cell) {
  LocalPlanner planner(planning());
  TaskExecutor executive(planning().model(), cell, planner, robot, simulation);
  return executive.run(cups_on_tray_plan());
}

TEST(PhysicalSuccess, TheCellReportsWhatTheHandHolds) {
  const Workcell cell = tray_moved();
  SimulatedCell simulation(planning().model(), cell);
  PhysicalRobot robot(simulation, [](HandReport&) {});
  const ExecutionReport report = run_with(robot, simulation, cell);
  ASSERT_TRUE(report.succeeded) << report.failure;
  // move_to(cup_1), grasp(cup_1)'s fingers, its one point, move_to(tray), release(cup_1)'s fingers...
  ASSERT_GE(robot.outcomes.size(), 5U);
  for (const CommandOutcome& outcome : robot.outcomes) {
    ASSERT_TRUE(outcome.hand.has_value()) << "the simulated cell always knows";
    EXPECT_TRUE(outcome.hand->slips.empty()) << "the kinematic world does not slip";
  }
  EXPECT_FALSE(robot.outcomes[0].hand->held) << "nothing held yet";
  EXPECT_EQ(robot.outcomes[1].hand->held, std::optional<std::string>("cup_1")) << "the fingers closed on it";
  EXPECT_EQ(robot.outcomes[3].hand->held, std::optional<std::string>("cup_1")) << "carried to the tray";
  EXPECT_FALSE(robot.outcomes[4].hand->held) << "released";
}

TEST(PhysicalSuccess, ACupTooSlipperyForTheGripSlipsInMujocoAndFailsItsNode) {
  // 2 x 0.03 x 20 N of friction cannot hold 0.3 kg (2.9 N): the cup slides out of the fingers
  // while the arm lifts it.
  Workcell cell = tray_moved();
  cell.physics_keys.push_back({"cup_1", 0.3, 0.03});
  SimulatedCell simulation(planning().model(), cell, controller::WorldKind::kMujoco);
  LocalPlanner planner(planning());
  TaskExecutor executive(planning().model(), cell, planner, simulation, simulation);
  const ExecutionReport report = executive.run(cups_on_tray_plan());
  EXPECT_FALSE(report.succeeded) << "a slipped cup is not a success";
  const bool slipped = report.failure.find("'cup_1' slipped") != std::string::npos;
  const bool dropped = report.failure.find("'cup_1' was dropped") != std::string::npos;
  EXPECT_TRUE(slipped || dropped) << report.failure;
  const auto failed = std::find_if(report.nodes.begin(), report.nodes.end(), [](const NodeStatus& node) {
    return node.state == NodeState::kFailure && !node.reason.empty();
  });
  ASSERT_NE(failed, report.nodes.end());
  EXPECT_NE(failed->reason.find("cup_1"), std::string::npos) << failed->reason;
  EXPECT_FALSE(simulation.physics(cups_on_tray_plan()).slips.empty()) << "the world recorded the slip";
}

TEST(PhysicalSuccess, ASlipOfTheHeldObjectFailsItsNode) {
  const Workcell cell = tray_moved();
  SimulatedCell simulation(planning().model(), cell);
  PhysicalRobot robot(simulation, [](HandReport& hand) { hand.slips.push_back({4.25, "cup_1", 0.007}); });
  const ExecutionReport report = run_with(robot, simulation, cell);
  EXPECT_FALSE(report.succeeded);
  EXPECT_EQ(report.failure, "move_to(tray): 'cup_1' slipped 7.0 mm in the hand at 4.250 s");
  EXPECT_EQ(report.nodes[kMoveToTray].state, NodeState::kFailure);
  EXPECT_EQ(report.nodes[kMoveToTray].reason, "'cup_1' slipped 7.0 mm in the hand at 4.250 s");
}

TEST(PhysicalSuccess, AHeldObjectGoneFromTheHandAfterTheMotionFailsItsNode) {
  const Workcell cell = tray_moved();
  SimulatedCell simulation(planning().model(), cell);
  PhysicalRobot robot(simulation, [](HandReport& hand) { hand.held.reset(); });
  const ExecutionReport report = run_with(robot, simulation, cell);
  EXPECT_FALSE(report.succeeded);
  EXPECT_EQ(report.failure, "move_to(tray): 'cup_1' was dropped: it is no longer between the fingers");
  EXPECT_EQ(report.nodes[kMoveToTray + 1].state, NodeState::kIdle) << "nothing runs after the drop";
}

TEST(PhysicalSuccess, ASlipOfAnotherObjectIsNotTheHeldOnes) {
  const Workcell cell = tray_moved();
  SimulatedCell simulation(planning().model(), cell);
  PhysicalRobot robot(simulation, [](HandReport& hand) { hand.slips.push_back({4.25, "cup_2", 0.007}); });
  const ExecutionReport report = run_with(robot, simulation, cell);
  EXPECT_TRUE(report.succeeded) << report.failure;
}

}  // namespace
}  // namespace showme::executive
