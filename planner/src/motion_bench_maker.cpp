#include "showme/planner/motion_bench_maker.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <set>

#include "showme/core/error.hpp"
#include "showme/core/text_file.hpp"

namespace showme::planner {
namespace {

// yaml-cpp with the file's name and the line of the offending node in every error.
class Reader {
 public:
  explicit Reader(const std::filesystem::path& path) : source_(path.string()) {
    const std::string text = read_text_file(path, "MoveIt YAML file");
    try {
      root_ = YAML::Load(text);
    } catch (const YAML::ParserException& error) {
      throw InvalidInputError(fmt::format("{}:{}: {}", source_, error.mark.line + 1, error.msg));
    }
    if (!root_.IsMap()) throw InvalidInputError(fmt::format("{}:1: expected a YAML mapping", source_));
  }

  [[nodiscard]] const YAML::Node& root() const { return root_; }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& problem) const {
    const int line = node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 1;
    throw InvalidInputError(fmt::format("{}:{}: {}", source_, line, problem));
  }

  // parent[key], which must exist.
  [[nodiscard]] YAML::Node child(const YAML::Node& parent, const char* key, const char* where) const {
    if (!parent.IsMap()) fail(parent, fmt::format("{} must be a mapping", where));
    YAML::Node node = parent[key];
    if (!node.IsDefined() || node.IsNull()) fail(parent, fmt::format("{} has no '{}'", where, key));
    return node;
  }

  [[nodiscard]] YAML::Node sequence(const YAML::Node& parent, const char* key, const char* where) const {
    YAML::Node node = child(parent, key, where);
    if (!node.IsSequence()) fail(node, fmt::format("{}.{} must be a list", where, key));
    return node;
  }

  [[nodiscard]] double number(const YAML::Node& node, const std::string& what) const {
    double value = 0.0;
    try {
      if (!node.IsScalar()) fail(node, fmt::format("{} must be a number", what));
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, fmt::format("{} must be a number, not '{}'", what, node.Scalar()));
    }
    if (!std::isfinite(value)) fail(node, fmt::format("{} is not finite", what));
    return value;
  }

  [[nodiscard]] std::vector<double> numbers(const YAML::Node& node, const std::string& what, std::size_t count) const {
    if (!node.IsSequence() || (count > 0 && node.size() != count)) {
      fail(node, count > 0 ? fmt::format("{} must be a list of {} numbers", what, count)
                           : fmt::format("{} must be a list of numbers", what));
    }
    std::vector<double> values;
    for (const auto& entry : node) values.push_back(number(entry, what));
    return values;
  }

  [[nodiscard]] std::string text(const YAML::Node& node, const std::string& what) const {
    if (!node.IsScalar()) fail(node, fmt::format("{} must be a string", what));
    return node.Scalar();
  }

  [[nodiscard]] bool boolean(const YAML::Node& node, const std::string& what) const {
    try {
      if (node.IsScalar()) return node.as<bool>();
    } catch (const YAML::Exception&) {}
    fail(node,
         fmt::format("{} must be true or false, not '{}'", what, node.IsScalar() ? node.Scalar() : "a collection"));
  }

  [[nodiscard]] Pose pose(const YAML::Node& node, const std::string& what) const {
    if (!node.IsMap()) fail(node, fmt::format("{} must be a mapping with position and orientation", what));
    const auto position = numbers(child(node, "position", what.c_str()), what + " position", 3);
    Pose pose;
    pose.position = {position[0], position[1], position[2]};
    if (node["orientation"].IsDefined()) {
      const auto xyzw = numbers(node["orientation"], what + " orientation (x, y, z, w)", 4);
      const Eigen::Quaterniond q(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
      if (q.norm() < 1e-9) fail(node["orientation"], fmt::format("{} orientation is a zero quaternion", what));
      pose.orientation = q.normalized();
    }
    return pose;
  }

  // name -> position of a sensor_msgs/JointState.
  [[nodiscard]] std::map<std::string, double> joint_state(const YAML::Node& node, const char* where) const {
    const YAML::Node names = sequence(node, "name", where);
    const YAML::Node positions = sequence(node, "position", where);
    if (names.size() != positions.size()) {
      fail(positions, fmt::format("{} lists {} names and {} positions", where, names.size(), positions.size()));
    }
    std::map<std::string, double> state;
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string name = text(names[i], "joint name");
      if (!state.emplace(name, number(positions[i], fmt::format("position of {}", name))).second) {
        fail(names[i], fmt::format("{} lists joint '{}' twice", where, name));
      }
    }
    return state;
  }

 private:
  std::string source_;
  YAML::Node root_;
};

SceneObject primitive(const Reader& reader, const YAML::Node& node, const std::string& name, const Pose& pose) {
  const std::string what = fmt::format("object '{}'", name);
  if (!node.IsMap()) reader.fail(node, what + ": a primitive must be a mapping with type and dimensions");
  const std::string type = reader.text(reader.child(node, "type", what.c_str()), what + " type");
  SceneObject object;
  object.name = name;
  object.pose = pose;
  const YAML::Node dimensions = reader.child(node, "dimensions", what.c_str());
  if (type == "box") {
    // shape_msgs/SolidPrimitive BOX_X, BOX_Y, BOX_Z.
    const auto d = reader.numbers(dimensions, what + " box dimensions [x, y, z]", 3);
    object.shape = ShapeType::kBox;
    object.dimensions = {d[0], d[1], d[2]};
  } else if (type == "cylinder") {
    // CYLINDER_HEIGHT = 0, CYLINDER_RADIUS = 1.
    const auto d = reader.numbers(dimensions, what + " cylinder dimensions [height, radius]", 2);
    object.shape = ShapeType::kCylinder;
    object.dimensions = {d[1], d[0], 0.0};
  } else if (type == "sphere") {
    const auto d = reader.numbers(dimensions, what + " sphere dimensions [radius]", 1);
    object.shape = ShapeType::kSphere;
    object.dimensions = {d[0], 0.0, 0.0};
  } else {
    reader.fail(node["type"], fmt::format("{}: primitive type '{}' is not box, cylinder or sphere", what, type));
  }
  for (const double d : object.dimensions) {
    if (d < 0.0) reader.fail(dimensions, what + ": negative dimension");
  }
  const std::size_t used = object.shape == ShapeType::kBox ? 3 : object.shape == ShapeType::kCylinder ? 2 : 1;
  for (std::size_t i = 0; i < used; ++i) {
    if (object.dimensions[i] <= 0.0) reader.fail(dimensions, what + ": dimensions must be positive");
  }
  return object;
}

}  // namespace

std::vector<std::string> panda_arm_joint_names() {
  return {"panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4",
          "panda_joint5", "panda_joint6", "panda_joint7"};
}

BenchmarkScene read_benchmark_scene(const std::filesystem::path& path) {
  const Reader reader(path);
  BenchmarkScene scene;
  const YAML::Node& root = reader.root();

  if (root["world"].IsDefined()) {
    const YAML::Node world = root["world"];
    if (world["collision_objects"].IsDefined()) {
      const YAML::Node objects = reader.sequence(world, "collision_objects", "world");
      std::set<std::string> names;
      for (const auto& object : objects) {
        const std::string id = reader.text(reader.child(object, "id", "collision object"), "collision object id");
        if (!names.insert(id).second) reader.fail(object, fmt::format("collision object '{}' appears twice", id));
        const std::string where = fmt::format("collision object '{}'", id);
        if (object["meshes"].IsDefined() && object["meshes"].size() > 0) {
          reader.fail(object["meshes"], where + ": meshes are not supported");
        }
        if (object["planes"].IsDefined() && object["planes"].size() > 0) {
          reader.fail(object["planes"], where + ": planes are not supported");
        }
        const YAML::Node primitives = reader.sequence(object, "primitives", where.c_str());
        const YAML::Node poses = reader.sequence(object, "primitive_poses", where.c_str());
        if (primitives.size() != poses.size()) {
          reader.fail(poses,
                      fmt::format("{}: {} primitives but {} primitive poses", where, primitives.size(), poses.size()));
        }
        Pose frame;
        if (object["pose"].IsDefined()) frame = reader.pose(object["pose"], where + " pose");
        for (std::size_t k = 0; k < primitives.size(); ++k) {
          const std::string name = primitives.size() == 1 ? id : fmt::format("{}/{}", id, k);
          const Pose pose = frame * reader.pose(poses[k], where + " primitive pose");
          scene.objects.push_back(primitive(reader, primitives[k], name, pose));
        }
      }
    }
  }

  if (root["allowed_collision_matrix"].IsDefined()) {
    const YAML::Node acm = root["allowed_collision_matrix"];
    const YAML::Node names = reader.sequence(acm, "entry_names", "allowed_collision_matrix");
    const YAML::Node values = reader.sequence(acm, "entry_values", "allowed_collision_matrix");
    if (values.size() != names.size()) {
      reader.fail(values, fmt::format("allowed_collision_matrix: {} names but {} rows", names.size(), values.size()));
    }
    std::vector<std::string> entry_names;
    for (const auto& name : names) entry_names.push_back(reader.text(name, "allowed_collision_matrix entry name"));
    std::vector<std::vector<bool>> matrix(entry_names.size());
    for (std::size_t i = 0; i < entry_names.size(); ++i) {
      const YAML::Node row = values[i];
      const YAML::Node entries = row.IsMap() ? reader.sequence(row, "enabled", "allowed_collision_matrix row") : row;
      if (!entries.IsSequence() || entries.size() != entry_names.size()) {
        reader.fail(row, fmt::format("allowed_collision_matrix row {} ('{}') must have {} entries", i, entry_names[i],
                                     entry_names.size()));
      }
      for (std::size_t j = 0; j < entry_names.size(); ++j) {
        matrix[i].push_back(reader.boolean(entries[j], "allowed_collision_matrix entry"));
      }
    }
    for (std::size_t i = 0; i < entry_names.size(); ++i) {
      for (std::size_t j = i + 1; j < entry_names.size(); ++j) {
        if (matrix[i][j] != matrix[j][i]) {
          reader.fail(
              values[i],
              fmt::format("allowed_collision_matrix is not symmetric: ({}, {}) is {} but ({}, {}) is {}",
                          entry_names[i], entry_names[j], matrix[i][j], entry_names[j], entry_names[i], matrix[j][i]));
        }
        if (matrix[i][j])
          scene.allowed_collisions.emplace_back(std::min(entry_names[i], entry_names[j]),
                                                std::max(entry_names[i], entry_names[j]));
      }
    }
  }
  return scene;
}

BenchmarkRequest read_benchmark_request(const std::filesystem::path& path, const std::vector<std::string>& arm_joints) {
  const Reader reader(path);
  const YAML::Node& root = reader.root();
  BenchmarkRequest request;
  if (root["group_name"].IsDefined()) request.group_name = reader.text(root["group_name"], "group_name");
  if (root["planner_id"].IsDefined()) request.planner_id = reader.text(root["planner_id"], "planner_id");
  if (root["allowed_planning_time"].IsDefined()) {
    request.allowed_planning_time = reader.number(root["allowed_planning_time"], "allowed_planning_time");
  }

  const YAML::Node start_state = reader.child(root, "start_state", "the request");
  const YAML::Node joint_state = reader.child(start_state, "joint_state", "start_state");
  const auto start = reader.joint_state(joint_state, "start_state.joint_state");
  const auto dof = static_cast<Eigen::Index>(arm_joints.size());
  request.start.resize(dof);
  for (Eigen::Index i = 0; i < dof; ++i) {
    const auto& name = arm_joints[static_cast<std::size_t>(i)];
    const auto it = start.find(name);
    if (it == start.end()) reader.fail(joint_state, fmt::format("start_state has no position for {}", name));
    request.start[i] = it->second;
  }
  for (const auto& [name, position] : start) {
    if (name.find("finger_joint") != std::string::npos) request.start_gripper_width += position;
  }

  const YAML::Node goals = reader.sequence(root, "goal_constraints", "the request");
  if (goals.size() != 1) reader.fail(goals, fmt::format("expected one goal constraint, found {}", goals.size()));
  const YAML::Node constraints = reader.sequence(goals[0], "joint_constraints", "goal_constraints[0]");
  std::map<std::string, double> goal;
  for (const auto& constraint : constraints) {
    const std::string name = reader.text(reader.child(constraint, "joint_name", "joint constraint"), "joint_name");
    const double position = reader.number(reader.child(constraint, "position", "joint constraint"),
                                          fmt::format("goal position of {}", name));
    if (std::find(arm_joints.begin(), arm_joints.end(), name) == arm_joints.end()) {
      reader.fail(constraint, fmt::format("joint goal for '{}', which is not one of the arm's joints", name));
    }
    if (!goal.emplace(name, position).second)
      reader.fail(constraint, fmt::format("joint goal for {} given twice", name));
  }
  request.goal.resize(dof);
  for (Eigen::Index i = 0; i < dof; ++i) {
    const auto& name = arm_joints[static_cast<std::size_t>(i)];
    const auto it = goal.find(name);
    if (it == goal.end()) reader.fail(constraints, fmt::format("the joint goal has no constraint on {}", name));
    request.goal[i] = it->second;
  }
  return request;
}

std::vector<BenchmarkProblem> read_benchmark_scenario(const std::filesystem::path& directory,
                                                      const std::vector<std::string>& arm_joints) {
  std::error_code error;
  if (!std::filesystem::is_directory(directory, error)) {
    throw InvalidInputError(fmt::format("{}: not a directory of MotionBenchMaker problems", directory.string()));
  }
  const std::regex pattern("(scene|request)([0-9]+)\\.yaml");
  std::map<int, std::pair<std::filesystem::path, std::filesystem::path>> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    std::smatch match;
    const std::string name = entry.path().filename().string();
    if (!std::regex_match(name, match, pattern)) continue;
    auto& pair = files[std::stoi(match[2].str())];
    (match[1] == "scene" ? pair.first : pair.second) = entry.path();
  }
  if (files.empty()) throw InvalidInputError(fmt::format("{}: no sceneNNNN.yaml files", directory.string()));
  std::vector<BenchmarkProblem> problems;
  const std::string scenario =
      directory.filename().empty() ? directory.parent_path().filename().string() : directory.filename().string();
  for (const auto& [index, paths] : files) {
    if (paths.first.empty() || paths.second.empty()) {
      throw InvalidInputError(fmt::format("{}: problem {:04d} has a {} but no {}", directory.string(), index,
                                          paths.first.empty() ? "request" : "scene",
                                          paths.first.empty() ? "scene" : "request"));
    }
    problems.push_back(
        {scenario, index, read_benchmark_scene(paths.first), read_benchmark_request(paths.second, arm_joints)});
  }
  return problems;
}

}  // namespace showme::planner
