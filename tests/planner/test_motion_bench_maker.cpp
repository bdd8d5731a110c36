// The MotionBenchMaker reader on the shipped problems (counts, a known scene and request, the
// matrix) and on malformed files; and how many shipped start and goal states the project's
// collision model finds valid, per scenario.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "showme/core/error.hpp"
#include "showme/planner/collision_world.hpp"
#include "showme/planner/motion_bench_maker.hpp"

namespace showme::planner {
namespace {

namespace fs = std::filesystem;

const fs::path kProblems = fs::path(SHOWME_BENCHMARKS_DIR) / "motionbenchmaker-panda";
const std::vector<std::string> kScenarios{"bookshelf_small_panda", "bookshelf_tall_panda", "box_panda",
                                          "table_pick_panda", "table_under_pick_panda"};

#define SKIP_WITHOUT_PROBLEMS() \
  if (!fs::is_directory(kProblems)) GTEST_SKIP() << "no MotionBenchMaker problems in " << kProblems

class TempFile {
 public:
  explicit TempFile(const std::string& text)
      : path_(fs::temp_directory_path() /
              ("showme_mbm_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++) + ".yaml")) {
    std::ofstream(path_) << text;
  }
  ~TempFile() { fs::remove(path_); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  fs::path path_;
};

std::string error_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const InvalidInputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(MotionBenchMaker, ReadsAKnownSceneAndRequest) {
  SKIP_WITHOUT_PROBLEMS();
  const auto scene = read_benchmark_scene(kProblems / "box_panda" / "scene0001.yaml");
  ASSERT_EQ(scene.objects.size(), 7u);
  const SceneObject& can = scene.objects[0];
  EXPECT_EQ(can.name, "Can1");
  EXPECT_EQ(can.shape, ShapeType::kCylinder);
  EXPECT_DOUBLE_EQ(can.dimensions[0], 0.03);  // radius (MoveIt's [height, radius] reordered)
  EXPECT_DOUBLE_EQ(can.dimensions[1], 0.14);
  EXPECT_NEAR(can.pose.position.x(), 0.5408380884576693, 1e-15);
  EXPECT_NEAR(can.pose.orientation.z(), 0.07406844364750122, 1e-12);
  EXPECT_EQ(scene.objects[1].name, "base");
  EXPECT_EQ(scene.objects[1].shape, ShapeType::kBox);
  EXPECT_DOUBLE_EQ(scene.objects[1].dimensions[2], 0.04);
  // 11 links: 55 pairs, of which the matrix allows (upper triangle, true entries) these many.
  AllowedCollisions acm(scene.allowed_collisions);
  EXPECT_TRUE(acm.allowed("panda_hand", "panda_leftfinger"));
  EXPECT_TRUE(acm.allowed("panda_link3", "panda_link0"));
  EXPECT_FALSE(acm.allowed("panda_hand", "panda_link0"));
  EXPECT_FALSE(acm.allowed("panda_link2", "panda_link5"));
  EXPECT_EQ(acm.size(), scene.allowed_collisions.size());

  const auto request = read_benchmark_request(kProblems / "box_panda" / "request0001.yaml");
  EXPECT_EQ(request.group_name, "panda_arm");
  EXPECT_EQ(request.planner_id, "BKPIECEGood");
  ASSERT_EQ(request.start.size(), 7);
  EXPECT_DOUBLE_EQ(request.start[3], -2.356);
  EXPECT_DOUBLE_EQ(request.start_gripper_width, 0.13);
  ASSERT_EQ(request.goal.size(), 7);
  EXPECT_DOUBLE_EQ(request.goal[0], 0.4534448383669427);
  EXPECT_DOUBLE_EQ(request.goal[6], -0.1898611792470702);
}

TEST(MotionBenchMaker, EveryScenarioHasAHundredProblems) {
  SKIP_WITHOUT_PROBLEMS();
  for (const auto& scenario : kScenarios) {
    const auto problems = read_benchmark_scenario(kProblems / scenario);
    EXPECT_EQ(problems.size(), 100u) << scenario;
    for (const auto& problem : problems) {
      EXPECT_EQ(problem.scenario, scenario);
      EXPECT_FALSE(problem.scene.objects.empty());
      EXPECT_EQ(problem.request.goal.size(), 7);
    }
  }
}

TEST(MotionBenchMaker, MalformedFilesNameTheFileAndLine) {
  const TempFile bad_cylinder(
      "world:\n"
      "  collision_objects:\n"
      "    - id: can\n"
      "      primitive_poses:\n"
      "        - position: [0, 0, 0]\n"
      "          orientation: [0, 0, 0, 1]\n"
      "      primitives:\n"
      "        - type: cylinder\n"
      "          dimensions: [0.1]\n");
  const std::string message = error_of([&] { (void)read_benchmark_scene(bad_cylinder.path()); });
  EXPECT_NE(message.find(bad_cylinder.path().string() + ":9:"), std::string::npos) << message;
  EXPECT_NE(message.find("[height, radius]"), std::string::npos) << message;

  const TempFile mesh(
      "world:\n  collision_objects:\n    - id: m\n      primitive_poses: [{position: [0, 0, 0]}]\n      primitives:\n  "
      "      - type: mesh\n          dimensions: []\n");
  EXPECT_NE(error_of([&] { (void)read_benchmark_scene(mesh.path()); }).find("'mesh'"), std::string::npos);

  const TempFile asymmetric(
      "allowed_collision_matrix:\n  entry_names: [a, b]\n  entry_values:\n    - [false, true]\n    - [false, false]\n");
  EXPECT_NE(error_of([&] { (void)read_benchmark_scene(asymmetric.path()); }).find("not symmetric"), std::string::npos);

  const TempFile unparsable("world: [1, 2\n");
  EXPECT_NE(error_of([&] { (void)read_benchmark_scene(unparsable.path()); }).find(unparsable.path().string() + ":"),
            std::string::npos);

  const TempFile missing_joint(
      "start_state:\n  joint_state:\n    name: [panda_joint1]\n    position: [0]\n"
      "goal_constraints:\n  - joint_constraints:\n      - joint_name: panda_joint1\n        position: 0\n");
  const std::string missing = error_of([&] { (void)read_benchmark_request(missing_joint.path()); });
  EXPECT_NE(missing.find(missing_joint.path().string() + ":3:"), std::string::npos) << missing;
  EXPECT_NE(missing.find("panda_joint2"), std::string::npos) << missing;

  const TempFile not_a_number("start_state:\n  joint_state:\n    name: [panda_joint1]\n    position: [zero]\n");
  const std::string nan = error_of([&] { (void)read_benchmark_request(not_a_number.path()); });
  EXPECT_NE(nan.find(":4:"), std::string::npos) << nan;

  EXPECT_NE(
      error_of([] { (void)read_benchmark_scene("/nonexistent/scene0001.yaml"); }).find("/nonexistent/scene0001.yaml"),
      std::string::npos);
}

// How many shipped start and goal states are free under the project's Panda: the scene's objects
// and allowed collision matrix on top of the sampled self-collision exclusions, the fingers at
// the Panda's full opening (the files say 0.065 m each, beyond the hand's travel).
TEST(MotionBenchMaker, StartAndGoalStatesAreValidUnderTheProjectsModel) {
  SKIP_WITHOUT_PROBLEMS();
  const RobotModel panda = RobotModel::panda();
  const SelfCollisionModel self_collision(panda);
  std::size_t total = 0;
  std::size_t valid_total = 0;
  std::map<std::string, int> culprits;
  for (const auto& scenario : kScenarios) {
    std::size_t valid = 0;
    std::size_t states = 0;
    for (const auto& problem : read_benchmark_scenario(kProblems / scenario)) {
      CollisionWorld world(panda, self_collision);
      world.set_objects(problem.scene.objects);
      world.allow(problem.scene.allowed_collisions);
      const double width = std::min(problem.request.start_gripper_width, panda.hand().max_opening());
      for (const auto* q : {&problem.request.start, &problem.request.goal}) {
        ++states;
        const bool limits = panda.within_limits(*q, 1e-6);
        const auto pair = world.first_collision(*q, width);
        if (limits && !pair) {
          ++valid;
        } else {
          ++culprits[!limits ? std::string("(joint limits)") : pair->first + " - " + pair->second];
          if (q == &problem.request.goal) {
            std::cout << scenario << " " << problem.index
                      << " goal: " << (!limits ? std::string("joint limits") : pair->first + " - " + pair->second)
                      << "\n";
          }
        }
      }
    }
    std::cout << scenario << ": " << valid << " of " << states << " start/goal states valid\n";
    RecordProperty(scenario + "_valid_states", static_cast<int>(valid));
    total += states;
    valid_total += valid;
  }
  for (const auto& [pair, count] : culprits) std::cout << "  " << count << " x " << pair << "\n";
  std::cout << "all: " << valid_total << " of " << total << "\n";
  EXPECT_GE(static_cast<double>(valid_total), 0.99 * static_cast<double>(total));
}

}  // namespace
}  // namespace showme::planner
