// The replica experiment of the paper (its Exp 2): the plan of a demonstration, executed by the
// simulated Panda (in the default world, MuJoCo) in new arrangements of the objects, leaves them as
// demonstrated relative to each other, with no unplanned contact, no slip and no torque past a limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <numbers>

#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/core/error.hpp"
#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/core/workcell.hpp"
#include "showme/dataset/demonstration_generator.hpp"
#include "showme/executive/placement_check.hpp"
#include "showme/executive/replica_physics.hpp"
#include "showme/executive/simulated_cell.hpp"
#include "showme/executive/task_executor.hpp"
#include "showme/planner/planning_context.hpp"

namespace showme::executive {
namespace {

const std::filesystem::path kDemonstration = std::filesystem::path(SHOWME_EXAMPLES_DIR) / "cups_on_tray";
constexpr double kDegree = std::numbers::pi / 180.0;

// The robot and its self-collision model, built once per test program.
const planner::PlanningContext& planning() {
  static const planner::PlanningContext context(planner::RobotModel::panda());
  return context;
}

const planner::RobotModel& panda() { return planning().model(); }

TaskPlan cups_on_tray_plan() {
  const SceneDescription scene = read_scene_description(kDemonstration / "scene.yaml");
  const PoseStream poses = read_pose_stream(kDemonstration / "poses.csv");
  return analysis::analyze_demonstration(poses, "poses.csv", scene, analysis::AnalysisParameters{}).task_plan;
}

// The time the node called `name` succeeded, or -1.
double success_time(const ExecutionReport& report, const std::string& name) {
  for (const auto& node : report.nodes) {
    if (node.node_name == name && node.state == NodeState::kSuccess) return node.time_s;
  }
  return -1.0;
}

// The physics of a replica that succeeded: nothing touched that no action planned, nothing slipped
// in the hand, no joint past its torque limit, and the objects came to rest before the judging.
// Returns the final poses once settled.
std::vector<ElementPose> settled_physically(SimulatedCell& simulation, const TaskPlan& plan) {
  ReplicaPhysics physics = simulation.physics(plan);
  physics.settling = simulation.settle();
  for (const auto& contact : physics.unplanned_contacts) {
    std::cout << "unplanned contact at " << contact.time_s << " s: " << contact.body_a << " - " << contact.body_b
              << "\n";
  }
  EXPECT_TRUE(physics.unplanned_contacts.empty()) << physics.unplanned_contacts.size() << " unplanned";
  EXPECT_TRUE(physics.slips.empty()) << physics.slips.front().object << " slipped";
  EXPECT_LE(physics.peak_torque_fraction, 1.0);
  EXPECT_TRUE(physics.settling->settled);
  auto poses = simulation.fresh_object_poses(std::chrono::milliseconds(0));
  EXPECT_TRUE(poses.has_value());
  return poses.value_or(std::vector<ElementPose>{});
}

class Replica : public ::testing::TestWithParam<std::string> {};

TEST_P(Replica, CupsEndOnTheTrayAsDemonstrated) {
  static const TaskPlan plan = cups_on_tray_plan();
  ASSERT_EQ(plan.activities.size(), 2U);
  const SceneDescription scene = read_scene_description(kDemonstration / "scene.yaml");
  const Workcell cell = read_workcell(kDemonstration / "workcells" / (GetParam() + ".yaml"), &scene);

  SimulatedCell simulation(panda(), cell);
  LocalPlanner planner(planning());
  TaskExecutor executive(panda(), cell, planner, simulation, simulation);
  std::vector<NodeStatus> statuses;
  ExecutionReport report = executive.run(plan, [&](const NodeStatus& status) {
    if (status.state == NodeState::kRunning) simulation.begin_node(status.node_id, status.node_name);
    statuses.push_back(status);
  });
  ASSERT_TRUE(report.succeeded) << report.failure;
  report.final_object_poses = settled_physically(simulation, plan);

  // Every node ran once and succeeded, in tree order; the tree is what the plan holds.
  EXPECT_EQ(report.nodes.size(), 1U + 2U + 8U);
  EXPECT_TRUE(std::all_of(report.nodes.begin(), report.nodes.end(),
                          [](const auto& node) { return node.state == NodeState::kSuccess; }));
  EXPECT_EQ(statuses.size(), 2 * report.nodes.size()) << "running, then success, for each";
  EXPECT_LT(success_time(report, "release(cup_1)"), success_time(report, "move_to(cup_2)")) << "cup 1 before cup 2";
  EXPECT_GE(success_time(report, "release(cup_1)"), 0.0);

  const auto placements = check_placements(plan, report.final_object_poses);
  ASSERT_EQ(placements.size(), 2U);
  for (const auto& placement : placements) {
    SCOPED_TRACE(placement.object);
    EXPECT_EQ(placement.target, "tray");
    EXPECT_LT(placement.position_error_m, 0.01);
    EXPECT_LT(placement.yaw_error_rad, 5.0 * kDegree);
    std::cout << GetParam() << ": " << placement.object << " on " << placement.target << " "
              << placement.position_error_m * 1000 << " mm and " << placement.yaw_error_rad / kDegree
              << " deg of yaw from the demonstrated relative pose\n";
  }
  for (const std::string cup : {"cup_1", "cup_2"}) {
    const auto moved = std::find_if(report.final_object_poses.begin(), report.final_object_poses.end(),
                                    [&](const auto& element) { return element.name == cup; });
    ASSERT_NE(moved, report.final_object_poses.end());
    EXPECT_GT((moved->pose.position - cell.find_object(cup)->pose.position).norm(), 0.15) << cup << " was carried";
  }
  EXPECT_GT(simulation.robot().time_s(), 5.0) << "simulated seconds of motion";
  std::cout << GetParam() << ": " << simulation.robot().time_s() << " s of simulated motion, " << report.duration_s
            << " s to plan and simulate\n";
  // The tray itself stayed where it was.
  const auto tray = std::find_if(report.final_object_poses.begin(), report.final_object_poses.end(),
                                 [](const auto& element) { return element.name == "tray"; });
  ASSERT_NE(tray, report.final_object_poses.end());
  // Not a micrometre: the physics world lets the tray settle onto the table.
  EXPECT_LT((tray->pose.position - cell.find_object("tray")->pose.position).norm(), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(ThreeArrangements, Replica,
                         ::testing::Values("tray_moved", "cups_swapped", "cups_beyond_tray"));

TEST(Executive, RefusesAPlanWhoseObjectsTheWorkcellLacks) {
  const TaskPlan plan = cups_on_tray_plan();
  const SceneDescription scene = read_scene_description(kDemonstration / "scene.yaml");
  Workcell cell = read_workcell(kDemonstration / "workcells" / "tray_moved.yaml", &scene);
  std::erase_if(cell.objects, [](const SceneObject& object) { return object.name == "cup_2"; });
  SimulatedCell simulation(panda(), cell);
  LocalPlanner planner(planning());
  TaskExecutor executive(panda(), cell, planner, simulation, simulation);
  try {
    (void)executive.run(plan);
    FAIL() << "ran a plan with an object the workcell lacks";
  } catch (const InvalidInputError& error) {
    EXPECT_NE(std::string(error.what()).find("does not describe object 'cup_2'"), std::string::npos) << error.what();
  }
  EXPECT_EQ(simulation.robot().ticks(), 0U) << "nothing moved";
}

// Weigh and box (workshop task 4): the profile onto the scale, let go, then into an open box that
// holds two others. The carried profile comes close to them in the box but never interacts with
// them; one of them is taken away for the replica.
TEST(Replica, WeighAndBoxSucceedsWithoutAProfileItOnlyPassedBy) {
  const dataset::Demonstration demonstration = dataset::generate_demonstration({dataset::Task::kWeighAndBox, 1, 1, 1});
  const std::string removed = "profile_b1";
  ASSERT_TRUE(demonstration.scene.is_object(removed));
  const TaskPlan plan = analysis::analyze_demonstration(demonstration.poses, demonstration.id, demonstration.scene,
                                                        analysis::AnalysisParameters{})
                            .task_plan;
  ASSERT_EQ(plan.activities.size(), 2U);
  for (const auto& activity : plan.activities) {
    for (const auto& primitive : activity.primitives) {
      ASSERT_NE(primitive.object, removed);
      ASSERT_NE(primitive.target, removed) << "the plan never names the profile passed by";
    }
  }

  // The objects where the demonstration started, but the removed profile; the Panda stands
  // 0.45 m before the middle of them, facing them.
  Workcell cell;
  Eigen::Vector2d low = Eigen::Vector2d::Constant(1e9), high = -low;
  for (const PoseSample& sample : demonstration.poses.samples) {
    if (sample.frame != 0 || !demonstration.scene.is_object(sample.element) || sample.element == removed) continue;
    const auto description =
        std::find_if(demonstration.scene.objects.begin(), demonstration.scene.objects.end(),
                     [&](const ObjectDescription& object) { return object.name == sample.element; });
    cell.objects.push_back({sample.element, ShapeType::kBox, *description->size, sample.pose});
    low = low.cwiseMin(sample.pose.position.head<2>());
    high = high.cwiseMax(sample.pose.position.head<2>());
  }
  ASSERT_NE(cell.find_object("box"), nullptr);
  cell.open_boxes.push_back({"box", 0.01});  // the generator's box has a 1 cm floor
  const Eigen::Vector2d middle = 0.5 * (low + high);
  cell.robot_base.position = Eigen::Vector3d(middle.x(), low.y() - 0.2, 0.0);
  cell.robot_base.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()));
  cell.table = SceneObject{"table",
                           ShapeType::kBox,
                           {high.x() - low.x() + 0.4, high.y() - low.y() + 0.6, 0.04},
                           Pose{Eigen::Vector3d(middle.x(), middle.y(), -0.02), Eigen::Quaterniond::Identity()}};

  SimulatedCell simulation(panda(), cell);
  LocalPlanner planner(planning());
  TaskExecutor executive(panda(), cell, planner, simulation, simulation);
  ExecutionReport report = executive.run(plan, [&](const NodeStatus& status) {
    if (status.state == NodeState::kRunning) simulation.begin_node(status.node_id, status.node_name);
  });
  ASSERT_TRUE(report.succeeded) << report.failure;
  // The fingers open to let go of profile_c in the box no further than keeps them clear of
  // profile_b2 beside it (docs/planner.md, release).
  report.final_object_poses = settled_physically(simulation, plan);
  const auto placements = check_placements(plan, report.final_object_poses);
  ASSERT_EQ(placements.size(), 1U);
  EXPECT_EQ(placements[0].target, "box");
  EXPECT_LT(placements[0].position_error_m, 0.01);
  EXPECT_LT(placements[0].yaw_error_rad, 5.0 * kDegree);
  std::cout << "weigh and box without " << removed << ": profile_c in the box " << placements[0].position_error_m * 1000
            << " mm and " << placements[0].yaw_error_rad / kDegree
            << " deg of yaw from the demonstrated relative pose\n";
}

}  // namespace
}  // namespace showme::executive
