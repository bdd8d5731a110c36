#include "showme/core/message_json.hpp"

#include <string_view>

#include "showme/core/pose_json.hpp"
#include "showme/core/segmentation_json.hpp"

namespace showme {
namespace {

using Json = nlohmann::ordered_json;

std::string_view name_of(NodeKind kind) {
  switch (kind) {
    case NodeKind::kHand:
      return "hand";
    case NodeKind::kObject:
      return "object";
    case NodeKind::kUnity:
      return "unity";
  }
  return "?";
}

std::string_view name_of(HoType type) { return type == HoType::kManipulation ? "manipulation" : "contact_only"; }

std::string_view name_of(OoType type) {
  switch (type) {
    case OoType::kNone:
      return "none";
    case OoType::kSignificant:
      return "significant";
    case OoType::kTemporary:
      return "temporary";
  }
  return "?";
}

std::string_view name_of(Topology topology) {
  switch (topology) {
    case Topology::kA:
      return "A";
    case Topology::kB:
      return "B";
    case Topology::kC:
      return "C";
    case Topology::kD:
      return "D";
  }
  return "?";
}

std::string_view name_of(TrajectoryOutcome outcome) {
  switch (outcome) {
    case TrajectoryOutcome::kAccepted:
      return "accepted";
    case TrajectoryOutcome::kRejected:
      return "rejected";
    case TrajectoryOutcome::kSucceeded:
      return "succeeded";
    case TrajectoryOutcome::kAborted:
      return "aborted";
  }
  return "?";
}

std::string_view name_of(NodeState state) {
  switch (state) {
    case NodeState::kIdle:
      return "idle";
    case NodeState::kRunning:
      return "running";
    case NodeState::kSuccess:
      return "success";
    case NodeState::kFailure:
      return "failure";
  }
  return "?";
}

}  // namespace

nlohmann::ordered_json message_json(const FramePoses& poses) {
  Json elements = Json::array();
  for (const auto& element : poses.elements)
    elements.push_back({{"name", element.name}, {"pose", pose_json(element.pose)}});
  return {{"demonstration", poses.demonstration},
          {"frame", poses.frame},
          {"time_s", poses.time_s},
          {"end_of_stream", poses.end_of_stream},
          {"elements", elements}};
}

nlohmann::ordered_json message_json(const SceneGraph& graph) {
  Json nodes = Json::array();
  for (const auto& node : graph.nodes) {
    Json json{{"name", node.name}, {"kind", name_of(node.kind)}, {"pose", pose_json(node.pose)}};
    if (node.kind == NodeKind::kUnity) json["members"] = node.members;
    nodes.push_back(std::move(json));
  }
  Json oo = nullptr;
  if (graph.oo) oo = {{"source", graph.oo->source}, {"target", graph.oo->target}, {"type", name_of(graph.oo->type)}};
  return {
      {"demonstration", graph.demonstration},
      {"hand", graph.hand},
      {"frame", graph.frame},
      {"time_s", graph.time_s},
      {"topology", name_of(graph.topology)},
      {"nodes", nodes},
      {"ho",
       {{"hand", graph.ho.hand}, {"target", graph.ho.target}, {"type", name_of(graph.ho.type)}, {"mi", graph.ho.mi}}},
      {"oo", oo}};
}

nlohmann::ordered_json message_json(const Segmentation& segmentation) { return segmentation_json(segmentation); }

nlohmann::ordered_json message_json(const TaskPlan& plan) {
  Json activities = Json::array();
  for (const auto& activity : plan.activities) {
    Json primitives = Json::array();
    for (const auto& primitive : activity.primitives) primitives.push_back(primitive_json(primitive));
    activities.push_back({{"hand", activity.hand}, {"object", activity.object}, {"primitives", primitives}});
  }
  return {
      {"demonstration", plan.demonstration}, {"behavior_tree_xml", plan.behavior_tree_xml}, {"activities", activities}};
}

nlohmann::ordered_json message_json(const TrajectoryCommand& command) {
  Json points = Json::array();
  for (const auto& point : command.trajectory.points) {
    points.push_back({{"time_from_start", point.time_from_start},
                      {"positions", point.positions},
                      {"velocities", point.velocities},
                      {"accelerations", point.accelerations}});
  }
  return {{"robot", command.robot},
          {"id", command.id},
          {"trajectory", {{"joint_names", command.trajectory.joint_names}, {"points", points}}}};
}

nlohmann::ordered_json message_json(const TrajectoryResult& result) {
  return {
      {"robot", result.robot}, {"id", result.id}, {"outcome", name_of(result.outcome)}, {"message", result.message}};
}

nlohmann::ordered_json message_json(const JointState& state) {
  return {{"robot", state.robot},         {"time_s", state.time_s},         {"names", state.names},
          {"positions", state.positions}, {"velocities", state.velocities}, {"gripper_width", state.gripper_width}};
}

nlohmann::ordered_json message_json(const GripperCommand& command) {
  return {{"robot", command.robot},
          {"id", command.id},
          {"action", command.action == GripperAction::kGrasp ? "grasp" : "move"},
          {"width", command.width},
          {"speed", command.speed},
          {"force", command.force}};
}

nlohmann::ordered_json message_json(const NodeStatus& status) {
  return {{"demonstration", status.demonstration},
          {"node_id", status.node_id},
          {"node_name", status.node_name},
          {"node_type", status.node_type},
          {"state", name_of(status.state)},
          {"reason", status.reason},
          {"time_s", status.time_s}};
}

}  // namespace showme
