// The executive when a peer is lost and when it is itself restarted, in-process on the simulated
// cell: a planner that stops answering mid-task is waited for and the action run again; a grasp
// whose controller was lost after the fingers closed is not closed again; a planner that does not
// come back fails its node with why; and a run that failed half-way leaves a progress
// file from which a new executive carries on — the finished actions not repeated, the cup still in
// the hand — to the cups on the tray.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/core/error.hpp"
#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/executive/execution_progress.hpp"
#include "showme/executive/placement_check.hpp"
#include "showme/executive/simulated_cell.hpp"
#include "showme/executive/task_executor.hpp"
#include "showme/planner/planning_context.hpp"
#include "temporary_directory.hpp"

namespace showme::executive {
namespace {

using namespace std::chrono_literals;

const std::filesystem::path kDemonstration = std::filesystem::path(SHOWME_EXAMPLES_DIR) / "cups_on_tray";

// The robot and its self-collision model, built once per test program.
const planner::PlanningContext& planning() {
  static const planner::PlanningContext context(planner::RobotModel::panda());
  return context;
}

const planner::RobotModel& panda() { return planning().model(); }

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

// The real planner, unreachable from its `first_lost`th request on: for `lost_for` requests, or
// for good; wait_until_available() says whether it is back by then.
class InterruptedPlanner final : public PlannerClient {
 public:
  InterruptedPlanner(int first_lost, int lost_for)
      : planner_(planning()), first_lost_(first_lost), lost_for_(lost_for) {}

  PlanReply plan(const PlanRequest& request, std::chrono::milliseconds deadline) override {
    ++requests_;
    if (requests_ >= first_lost_ && (lost_for_ < 0 || requests_ < first_lost_ + lost_for_)) {
      throw TimeoutError("no reply from the 'planner' service within 10000 ms");
    }
    return planner_.plan(request, deadline);
  }
  bool wait_until_available(std::chrono::milliseconds /*timeout*/) override { return lost_for_ >= 0; }

 private:
  LocalPlanner planner_;
  int first_lost_;
  int lost_for_;
  int requests_{0};
};

// The simulated cell whose `lost_at`th trajectory never gets an answer (the controller died as it
// took it): its fingers and joint states answer as ever.
class InterruptedRobot final : public RobotClient {
 public:
  InterruptedRobot(SimulatedCell& cell, int lost_at) : cell_(cell), lost_at_(lost_at) {}

  std::optional<JointState> joint_state(std::chrono::milliseconds timeout) override {
    return cell_.joint_state(timeout);
  }
  CommandOutcome execute(const JointTrajectory& trajectory, std::chrono::milliseconds deadline) override {
    if (++trajectories_ == lost_at_) throw TimeoutError("'panda' was lost during trajectory 7 (accepted, running)");
    return cell_.execute(trajectory, deadline);
  }
  CommandOutcome move_gripper(GripperAction action, double width, double speed, double force,
                              std::chrono::milliseconds deadline) override {
    return cell_.move_gripper(action, width, speed, force, deadline);
  }

 private:
  SimulatedCell& cell_;
  int lost_at_;
  int trajectories_{0};
};

std::vector<NodeStatus> statuses_of(const std::vector<NodeStatus>& statuses, std::uint32_t node) {
  std::vector<NodeStatus> found;
  std::copy_if(statuses.begin(), statuses.end(), std::back_inserter(found),
               [&](const NodeStatus& status) { return status.node_id == node; });
  return found;
}

void expect_cups_on_tray(const ExecutionReport& report) {
  const auto placements = check_placements(cups_on_tray_plan(), report.final_object_poses);
  ASSERT_EQ(placements.size(), 2U);
  for (const auto& placement : placements) {
    EXPECT_LT(placement.position_error_m, 0.01) << placement.object;
  }
}

// Node ids in pre-order: 0 the root, 1 the first activity, 2 move_to(cup_1), 3 grasp(cup_1),
// 4 move_to(tray), 5 release(cup_1), 6 the second activity, 7-10 cup 2's actions.
constexpr std::uint32_t kMoveToTray = 4;

TEST(ExecutiveRecovery, APlannerLostMidTaskIsWaitedForAndTheActionRunsAgain) {
  const Workcell cell = tray_moved();
  SimulatedCell simulation(panda(), cell);
  InterruptedPlanner planner(3, 2);  // move_to(tray)'s request and its first retry go unanswered
  ExecutiveOptions options;
  options.recovery_timeout = 1s;
  TaskExecutor executive(panda(), cell, planner, simulation, simulation, options);
  std::vector<NodeStatus> statuses;
  const ExecutionReport report =
      executive.run(cups_on_tray_plan(), [&](const NodeStatus& status) { statuses.push_back(status); });
  ASSERT_TRUE(report.succeeded) << report.failure;
  const auto node = statuses_of(statuses, kMoveToTray);
  ASSERT_EQ(node.size(), 6U) << "running, lost, back, lost, back, success";
  EXPECT_EQ(node[1].reason.rfind("planner lost: planner not available: no reply", 0), 0U) << node[1].reason;
  EXPECT_NE(node[1].reason.find("waiting up to 1 s for it to come back"), std::string::npos) << node[1].reason;
  EXPECT_EQ(node[2].reason, "the planner is back: running the action again");
  EXPECT_EQ(node[5].state, NodeState::kSuccess);
  expect_cups_on_tray(report);
}

TEST(ExecutiveRecovery, AGraspWhoseFingersClosedBeforeTheControllerWasLostIsNotRepeated) {
  const Workcell cell = tray_moved();
  SimulatedCell simulation(panda(), cell);
  InterruptedRobot robot(simulation, 2);  // grasp(cup_1)'s one-point trajectory, after the fingers closed
  LocalPlanner planner(planning());
  TaskExecutor executive(panda(), cell, planner, robot, simulation);
  std::vector<NodeStatus> statuses;
  const ExecutionReport report =
      executive.run(cups_on_tray_plan(), [&](const NodeStatus& status) { statuses.push_back(status); });
  ASSERT_TRUE(report.succeeded) << report.failure;
  const auto grasp = statuses_of(statuses, 3);
  ASSERT_EQ(grasp.size(), 4U) << "running, lost, back, success";
  EXPECT_EQ(grasp[1].reason.rfind("controller lost: controller not available: 'panda' was lost during trajectory", 0),
            0U)
      << grasp[1].reason;
  EXPECT_EQ(grasp[2].reason, "the controller is back: running the action again");
  EXPECT_EQ(grasp[3].state, NodeState::kSuccess);
  expect_cups_on_tray(report);
}

TEST(ExecutiveRecovery, APlannerThatDoesNotComeBackFailsTheNodeWithWhy) {
  const Workcell cell = tray_moved();
  SimulatedCell simulation(panda(), cell);
  InterruptedPlanner planner(3, -1);
  TaskExecutor executive(panda(), cell, planner, simulation, simulation);
  const ExecutionReport report = executive.run(cups_on_tray_plan());
  EXPECT_FALSE(report.succeeded);
  EXPECT_EQ(report.failure.rfind("move_to(tray): planner not available: no reply", 0), 0U) << report.failure;
  EXPECT_NE(report.failure.find("(not back within 30 s)"), std::string::npos) << report.failure;
}

TEST(ExecutiveRecovery, ARestartedExecutiveCarriesOnFromTheProgressWithTheCupInHand) {
  const ::showme::testing::TemporaryDirectory dir("showme_executive_progress");
  const Workcell cell = tray_moved();
  SimulatedCell simulation(panda(), cell);
  ExecutiveOptions options;
  options.progress_file = dir.path() / "progress.json";
  {
    // The first executive gets as far as the grasp: move_to(tray) fails for good.
    InterruptedPlanner planner(3, -1);
    TaskExecutor first(panda(), cell, planner, simulation, simulation, options);
    ASSERT_FALSE(first.run(cups_on_tray_plan()).succeeded);
  }
  const auto progress = read_execution_progress(options.progress_file);
  ASSERT_TRUE(progress.has_value());
  EXPECT_EQ(progress->done, (std::vector<std::uint32_t>{2, 3}));
  EXPECT_EQ(progress->held, std::optional<std::string>("cup_1"));
  EXPECT_EQ(progress->plan_digest, plan_digest(cups_on_tray_plan()));
  EXPECT_EQ(progress->initial_object_poses.size(), cell.objects.size());

  // A new one, on the same cell (the cup is still between the fingers), carries on.
  LocalPlanner planner(planning());
  TaskExecutor second(panda(), cell, planner, simulation, simulation, options);
  std::vector<NodeStatus> statuses;
  const ExecutionReport report =
      second.run(cups_on_tray_plan(), [&](const NodeStatus& status) { statuses.push_back(status); });
  ASSERT_TRUE(report.succeeded) << report.failure;
  for (const std::uint32_t done : {2U, 3U}) {
    const auto node = statuses_of(statuses, done);
    ASSERT_EQ(node.size(), 1U) << "not run again: " << done;
    EXPECT_EQ(node[0].state, NodeState::kSuccess);
    EXPECT_EQ(node[0].reason, "done before the executive restarted");
  }
  EXPECT_EQ(statuses_of(statuses, kMoveToTray).size(), 2U) << "running, success";
  EXPECT_EQ(report.initial_object_poses, progress->initial_object_poses) << "the arrangement before anything moved";
  expect_cups_on_tray(report);
  EXPECT_FALSE(std::filesystem::exists(options.progress_file)) << "a finished plan's progress is removed";
}

TEST(ExecutiveRecovery, TheProgressOfAnotherPlanIsNotCarriedOnAndAMalformedOneIsNamed) {
  const ::showme::testing::TemporaryDirectory dir("showme_executive_progress_other");
  const Workcell cell = tray_moved();
  ExecutiveOptions options;
  options.progress_file = dir.path() / "progress.json";
  write_execution_progress(options.progress_file,
                           {"cups_on_tray", "0123456789abcdef", {2, 3, 4, 5}, std::nullopt, std::nullopt, {}, {}});
  SimulatedCell simulation(panda(), cell);
  LocalPlanner planner(planning());
  TaskExecutor executive(panda(), cell, planner, simulation, simulation, options);
  std::vector<NodeStatus> statuses;
  ASSERT_TRUE(
      executive.run(cups_on_tray_plan(), [&](const NodeStatus& status) { statuses.push_back(status); }).succeeded);
  EXPECT_EQ(statuses.size(), 2U * 11U) << "every node ran: running, then success";

  std::ofstream(options.progress_file)
      << R"({"version": 1, "demonstration": "cups_on_tray", "plan_digest": "x", "done": [-1]})";
  try {
    (void)executive.run(cups_on_tray_plan());
    ADD_FAILURE() << "a malformed progress file was accepted";
  } catch (const InvalidInputError& error) {
    EXPECT_NE(std::string(error.what()).find(options.progress_file.string() + ": 'done' must be node ids"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace showme::executive
