#include "showme/executive/execution_report_json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace showme::executive {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// Absent objects have infinite errors, which JSON cannot hold: null.
nlohmann::ordered_json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json to_json(const TaskPlan& plan, const ExecutionReport& report, const std::vector<PlacementError>& placements) {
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
  json["final_object_poses"] = nlohmann::ordered_json::array();
  for (const ElementPose& element : report.final_object_poses) {
    const auto& p = element.pose.position;
    const auto& q = element.pose.orientation;
    json["final_object_poses"].push_back(
        {{"name", element.name}, {"position", {p.x(), p.y(), p.z()}}, {"orientation", {q.x(), q.y(), q.z(), q.w()}}});
  }
  json["placements"] = nlohmann::ordered_json::array();
  for (const PlacementError& placement : placements) {
    json["placements"].push_back({{"object", placement.object},
                                  {"target", placement.target},
                                  {"position_error_m", finite_or_null(placement.position_error_m)},
                                  {"yaw_error_deg", finite_or_null(placement.yaw_error_rad / kDegree)},
                                  {"angle_error_deg", finite_or_null(placement.angle_error_rad / kDegree)}});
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
    text += fmt::format("{} on {}: {:.2f} mm and {:.2f} deg of yaw from the demonstrated pose\n", placement.object,
                        placement.target, placement.position_error_m * 1000.0, placement.yaw_error_rad / kDegree);
  }
  return text;
}

}  // namespace showme::executive
