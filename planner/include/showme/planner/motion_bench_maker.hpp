// MotionBenchMaker problems as shipped (MoveIt planning-scene and motion-plan-request YAML): the
// world's boxes and cylinders, the allowed collision matrix, the start state and the joint goal.
// Only what the planner benchmarks use is read; other MoveIt fields are ignored.
#pragma once

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

#include "showme/core/planning.hpp"
#include "showme/planner/allowed_collisions.hpp"

namespace showme::planner {

struct BenchmarkScene {
  // Each primitive of each collision object, poses in the world (= robot base) frame; an object
  // of several primitives gives "<id>/<k>" names. Cylinders as SceneObject has them: {radius,
  // length} (MoveIt writes [height, radius]).
  std::vector<SceneObject> objects;
  // The matrix's allowed (true) entries, each unordered pair once.
  std::vector<NamePair> allowed_collisions;
};

struct BenchmarkRequest {
  std::string group_name;
  std::string planner_id;
  double allowed_planning_time{0.0};
  // In the order of the arm's joint names given to the reader.
  Eigen::VectorXd start;
  Eigen::VectorXd goal;
  // Sum of the finger joint positions of the start state (0 when it lists none). MotionBenchMaker
  // writes 0.065 per finger, beyond the Panda's 0.04: clamp before using it as an opening.
  double start_gripper_width{0.0};
};

struct BenchmarkProblem {
  std::string scenario;  // the directory's name, e.g. "box_panda"
  int index{0};          // NNNN of sceneNNNN.yaml / requestNNNN.yaml
  BenchmarkScene scene;
  BenchmarkRequest request;
};

// The Panda's arm joints, panda_joint1..7.
[[nodiscard]] std::vector<std::string> panda_arm_joint_names();

// Throw InvalidInputError with file and line for unreadable or malformed YAML, a primitive other
// than a box or cylinder, a matrix that is not square or not symmetric, a request without exactly
// one joint goal over the arm's joints or a start state missing one of them.
[[nodiscard]] BenchmarkScene read_benchmark_scene(const std::filesystem::path& path);
[[nodiscard]] BenchmarkRequest read_benchmark_request(
    const std::filesystem::path& path, const std::vector<std::string>& arm_joints = panda_arm_joint_names());
// Every sceneNNNN.yaml of the directory with its requestNNNN.yaml, by index. A scene without its
// request (or the reverse) is an InvalidInputError.
[[nodiscard]] std::vector<BenchmarkProblem> read_benchmark_scenario(
    const std::filesystem::path& directory, const std::vector<std::string>& arm_joints = panda_arm_joint_names());

}  // namespace showme::planner
