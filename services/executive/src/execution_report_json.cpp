#include "showme/executive/execution_report_json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "showme/core/text_file.hpp"

namespace showme::executive {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// Absent objects have infinite errors, which JSON cannot hold: null.
nlohmann::ordered_json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json point_json(const Eigen::Vector3d& point) { return {point.x(), point.y(), point.z()}; }

nlohmann::ordered_json pose_json(const Pose& pose) {
  const auto& q = pose.orientation;
  return {{"position", point_json(pose.position)},
          {"orientation", {q.x(), q.y(), q.z(), q.w()}},
          {"yaw_deg", yaw_of(q) / kDegree}};
}

nlohmann::ordered_json element_poses_json(const std::vector<ElementPose>& elements) {
  auto json = nlohmann::ordered_json::array();
  for (const ElementPose& element : elements) {
    const auto entry = pose_json(element.pose);
    json.push_back(nlohmann::ordered_json{{"name", element.name}});
    json.back().update(entry);
  }
  return json;
}

// Dimensions as the planner's shapes have them: a box's three sides, a cylinder's radius and
// length, a sphere's radius.
nlohmann::ordered_json shape_json(const SceneObject& object) {
  auto json = pose_json(object.pose);
  const auto& d = object.dimensions;
  switch (object.shape) {
    case ShapeType::kBox:
      json["shape"] = "box";
      json["dimensions"] = {d[0], d[1], d[2]};
      break;
    case ShapeType::kCylinder:
      json["shape"] = "cylinder";
      json["dimensions"] = {d[0], d[1]};
      break;
    case ShapeType::kSphere:
      json["shape"] = "sphere";
      json["dimensions"] = {d[0]};
      break;
  }
  return json;
}

}  // namespace

nlohmann::ordered_json to_json(const TaskPlan& plan, const ExecutionReport& report,
                               const std::vector<PlacementError>& placements) {
  nlohmann::ordered_json json;
  json["demonstration"] = plan.demonstration;
  json["succeeded"] = report.succeeded;
  json["failure"] = report.failure.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(report.failure);
  json["duration_s"] = report.duration_s;
  json["nodes"] = nlohmann::ordered_json::array();
  for (const NodeStatus& node : report.nodes) {
    json["nodes"].push_back({{"id", node.node_id},
                             {"name", node.node_name},
                             {"type", node.node_type},
                             {"state", to_string(node.state)},
                             {"reason", node.reason},
                             {"time_s", node.time_s}});
  }
  json["initial_object_poses"] = element_poses_json(report.initial_object_poses);
  json["final_object_poses"] = element_poses_json(report.final_object_poses);
  json["placements"] = nlohmann::ordered_json::array();
  for (const PlacementError& placement : placements) {
    json["placements"].push_back(
        {{"object", placement.object},
         {"target", placement.target},
         {"position_error_m", finite_or_null(placement.position_error_m)},
         {"yaw_error_deg", finite_or_null(placement.yaw_error_rad / kDegree)},
         {"angle_error_deg", finite_or_null(placement.angle_error_rad / kDegree)},
         {"demonstrated", pose_json(placement.demonstrated)},
         {"achieved", placement.achieved ? pose_json(*placement.achieved) : nlohmann::ordered_json(nullptr)},
         {"placed", placement.placed}});
  }
  return json;
}

nlohmann::ordered_json to_json(const Workcell& cell) {
  nlohmann::ordered_json json;
  json["robot_base"] = pose_json(cell.robot_base);
  json["table"] = cell.table ? shape_json(*cell.table) : nlohmann::ordered_json(nullptr);
  json["objects"] = nlohmann::ordered_json::array();
  for (const SceneObject& object : cell.objects) {
    json["objects"].push_back(nlohmann::ordered_json{{"name", object.name}});
    json["objects"].back().update(shape_json(object));
  }
  return json;
}

nlohmann::ordered_json to_json(const MotionPaths& paths) {
  nlohmann::ordered_json json;
  json["tip"] = nlohmann::ordered_json::array();
  for (const auto& point : paths.tip) json["tip"].push_back(point_json(point));
  json["tip_time_s"] = paths.tip_time_s;
  json["objects"] = nlohmann::ordered_json::object();
  for (const auto& [name, path] : paths.objects) {
    auto& points = json["objects"][name] = nlohmann::ordered_json::array();
    for (const auto& point : path) points.push_back(point_json(point));
  }
  return json;
}

nlohmann::ordered_json to_json(const std::vector<ExecutedTrajectory>& trajectories) {
  auto json = nlohmann::ordered_json::array();
  for (const ExecutedTrajectory& trajectory : trajectories) {
    auto times = nlohmann::ordered_json::array();
    auto positions = nlohmann::ordered_json::array();
    auto widths = nlohmann::ordered_json::array();
    for (const ExecutedSample& sample : trajectory.samples) {
      times.push_back(sample.time_s);
      positions.push_back(sample.positions);
      widths.push_back(sample.gripper_width);
    }
    json.push_back({{"node_id", trajectory.node_id},
                    {"name", trajectory.node_name},
                    {"joint_names", trajectory.joint_names},
                    {"time_s", std::move(times)},
                    {"positions", std::move(positions)},
                    {"gripper_width", std::move(widths)}});
  }
  return json;
}

std::string placement_summary(const std::vector<PlacementError>& placements) {
  std::string text;
  for (const PlacementError& placement : placements) {
    if (!std::isfinite(placement.position_error_m)) {
      text += fmt::format("{} on {}: not seen at the end\n", placement.object, placement.target);
      continue;
    }
    if (!placement.placed) {
      text += fmt::format("{} on {}: not placed (it did not move)\n", placement.object, placement.target);
      continue;
    }
    text += fmt::format("{} on {}: {:.2f} mm and {:.2f} deg of yaw from the demonstrated pose\n", placement.object,
                        placement.target, placement.position_error_m * 1000.0, placement.yaw_error_rad / kDegree);
  }
  return text;
}

void write_execution_report(const std::filesystem::path& path, const TaskPlan& plan, const ExecutionReport& report,
                            const std::vector<PlacementError>& placements, const std::string& workcell_file,
                            const Workcell& cell, const std::vector<ExecutedTrajectory>& executed) {
  auto record = to_json(plan, report, placements);
  record["workcell"] = workcell_file;
  record["cell"] = to_json(cell);
  record["executed_trajectories"] = to_json(executed);
  write_text_file(path, record.dump(2) + "\n", "execution report");
}

}  // namespace showme::executive
