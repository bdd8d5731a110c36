// The replica experiment end to end over generated tasks: the arrangement a demonstration gives
// the Panda, and the replicas of the ten tasks in the physics world (a replica: every placement
// within 1 cm and 5 deg, no unplanned contact, no slip; a failure names its reason).
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/dataset/benchmark_definition.hpp"
#include "showme/dataset/demonstration_generator.hpp"
#include "showme/evaluation/replica_evaluation.hpp"

namespace showme::evaluation {
namespace {

const planner::PlanningContext& planning() {
  static const planner::PlanningContext context(planner::RobotModel::panda());
  return context;
}

TEST(DemonstrationWorkcell, StandsThePandaBeforeTheFirstArrangementWithTheBoxOpen) {
  const auto demonstration = dataset::generate_demonstration({dataset::Task::kWeighAndBox, 6, 1, 6041});
  TaskPlan plan;
  ActivityPlan activity;
  Primitive into_box{PrimitiveType::kMoveTo, "profile_c", "box", Pose{}, {}};
  into_box.relative_pose->position = Eigen::Vector3d(0.0, 0.0, -0.015);
  activity.primitives.push_back(into_box);
  Primitive onto_scale{PrimitiveType::kMoveTo, "profile_c", "scale", Pose{}, {}};
  onto_scale.relative_pose->position = Eigen::Vector3d(0.0, 0.0, 0.035);
  activity.primitives.push_back(onto_scale);
  plan.activities.push_back(activity);

  const Workcell cell = demonstration_workcell(demonstration, plan);
  EXPECT_EQ(cell.objects.size(), demonstration.scene.objects.size());
  ASSERT_EQ(cell.open_boxes.size(), 1U) << "the box receives the profile below its top; the scale does not";
  EXPECT_EQ(cell.open_boxes.front().name, "box");
  for (const SceneObject& object : cell.objects) {
    const Eigen::Vector3d in_base = cell.robot_base.inverse().to_isometry() * object.pose.position;
    EXPECT_GT(in_base.x(), 0.15) << object.name << " stands before the arm";
    EXPECT_LT(in_base.head<2>().norm(), 0.855) << object.name << " within the Panda's reach";
  }
}

// The toast demonstration puts glass_1 beside glass_2, below its top: glass_2 stays a plain box
// (the held glass clinks against its side); a box something is put into becomes an open box.
TEST(DemonstrationWorkcell, AGlassClinkedBesideAnotherIsNoOpenBox) {
  const auto demonstration = dataset::generate_demonstration({dataset::Task::kToast, 1, 1, 1031});
  const TaskPlan plan = analysis::analyze_demonstration(demonstration.poses, demonstration.id, demonstration.scene,
                                                        analysis::AnalysisParameters{})
                            .task_plan;
  ASSERT_FALSE(plan.activities.empty());
  const auto& primitives = plan.activities.front().primitives;
  ASSERT_TRUE(std::any_of(primitives.begin(), primitives.end(), [](const Primitive& primitive) {
    return primitive.type == PrimitiveType::kMoveTo && primitive.target == "glass_2" && primitive.relative_pose &&
           primitive.relative_pose->position.z() < 0.075;
  })) << "glass_1 is put beside glass_2, below its top";
  EXPECT_TRUE(demonstration_workcell(demonstration, plan).open_boxes.empty());

  TaskPlan into = plan;
  Primitive inside{PrimitiveType::kMoveTo, "glass_1", "plate", Pose{}, {}};
  inside.relative_pose->position = Eigen::Vector3d(0.02, -0.03, 0.0);  // within the plate's footprint, below its top
  into.activities.front().primitives.push_back(inside);
  const Workcell cell = demonstration_workcell(demonstration, into);
  ASSERT_EQ(cell.open_boxes.size(), 1U);
  EXPECT_EQ(cell.open_boxes.front().name, "plate");
}

// glass_1 is clinked against glass_2's side: its grasp keeps the fingers off the faces that meet
// glass_2, or a finger meets glass_2 during the strokes. In the physics world, where the glass
// sits in the hand as the fingers centred it (the kinematic world's exact grasp happens to leave
// the finger a hair clear).
TEST(ReplicaEvaluation, ToastGraspsTheGlassWithItsFingersOffTheClinkingFaces) {
  const ReplicaCase toast = replicate_demonstration(
      dataset::generate_demonstration({dataset::Task::kToast, 1, 1, 1031}), planning(), controller::WorldKind::kMujoco);
  EXPECT_TRUE(toast.executed) << toast.failure;
  EXPECT_TRUE(toast.succeeded()) << toast.failure;
}

// Put beside glass_2 where the demonstration's boxes overlap, glass_1 stops clear of it: the
// kinematic world pushes nothing aside, and the pattern starts from there.
TEST(ReplicaEvaluation, ToastPutsTheGlassBesideTheOtherNotIntoIt) {
  const ReplicaCase toast =
      replicate_demonstration(dataset::generate_demonstration({dataset::Task::kToast, 1, 1, 1031}), planning(),
                              controller::WorldKind::kKinematic);
  EXPECT_TRUE(toast.succeeded()) << toast.failure;
}

TEST(ReplicaEvaluation, ReplicatesTheTenTasksInThePhysicsWorldAndNamesWhyEachFailed) {
  const auto definition = dataset::read_benchmark_definition(std::filesystem::path(SHOWME_SOURCE_DIR) /
                                                             "examples/benchmark/replica_10.yaml");
  ASSERT_EQ(definition.demonstrations.size(), 10U);
  std::vector<ReplicaCase> cases;
  for (const auto& spec : definition.demonstrations) {
    cases.push_back(
        replicate_demonstration(dataset::generate_demonstration(spec), planning(), controller::WorldKind::kMujoco));
  }
  const std::string table = replica_table_markdown(cases);
  std::cout << table;
  const auto replicated = std::count_if(cases.begin(), cases.end(), [](const ReplicaCase& c) { return c.succeeded(); });
  // Six of ten replicate (the goal, docs/results.md): toast since its glass is grasped with the
  // fingers off the faces clinked against the other, weigh_and_box since release keeps the fingers
  // clear of the box's other profiles and slow motions near contact keep a finger off the scale,
  // mark_profile since the stamp rests on the pad rather than being pushed into it. The others are
  // refused at a grasp the Franka Hand cannot make, each with its reason.
  EXPECT_GE(replicated, 6) << table;
  for (const char* task : {"toast", "clean_cooker", "move_profile", "move_assembly", "weigh_and_box", "mark_profile"}) {
    const auto found = std::find_if(cases.begin(), cases.end(), [&](const ReplicaCase& c) { return c.task == task; });
    ASSERT_NE(found, cases.end()) << task;
    EXPECT_TRUE(found->succeeded()) << task << ": " << found->failure;
  }
  for (const ReplicaCase& replica : cases) {
    if (!replica.succeeded()) {
      EXPECT_FALSE(replica.failure.empty()) << replica.demonstration << ": a failure names its reason";
    }
  }
}

}  // namespace
}  // namespace showme::evaluation
