#include "showme/dds/conversions.hpp"

#include <fmt/format.h>

#include <cstring>

#include "showme/core/error.hpp"
#include "showme/dds/detail/c_sequence.hpp"

namespace showme::dds {
namespace {

using detail::copy_string;
using detail::fill_doubles;
using detail::fill_sequence;
using detail::fill_strings;
using detail::read_doubles;
using detail::read_sequence;
using detail::read_string;
using detail::read_strings;

// C++ enums list their values in IDL order, so the C value is the index; a received value past
// the last one is rejected rather than cast into an invalid enum.
template <class Enum>
Enum enum_from_c(int value, int count, const char* type_name) {
  if (value < 0 || value >= count) {
    throw InvalidInputError(fmt::format("received {} value {} is out of range 0..{}", type_name, value, count - 1));
  }
  return static_cast<Enum>(value);
}

template <class CEnum, class Enum>
CEnum enum_to_c(Enum value) {
  return static_cast<CEnum>(static_cast<int>(value));
}

template <class Domain, class CType>
auto to_c_element() {
  return [](const Domain& value, CType& out) { to_c(value, out); };
}

template <class CType, class Domain>
auto from_c_element() {
  return [](const CType& value, Domain& out) { from_c(value, out); };
}

}  // namespace

void to_c(const Pose& value, showme_v2_Pose& out) {
  out.position = {value.position.x(), value.position.y(), value.position.z()};
  out.orientation = {value.orientation.x(), value.orientation.y(), value.orientation.z(), value.orientation.w()};
}

void from_c(const showme_v2_Pose& value, Pose& out) {
  out.position = {value.position.x, value.position.y, value.position.z};
  out.orientation =
      Eigen::Quaterniond(value.orientation.w, value.orientation.x, value.orientation.y, value.orientation.z);
}

void to_c(const ElementPose& value, showme_v2_ElementPose& out) {
  out.name = copy_string(value.name);
  to_c(value.pose, out.pose_in_table);
}

void from_c(const showme_v2_ElementPose& value, ElementPose& out) {
  out.name = read_string(value.name);
  from_c(value.pose_in_table, out.pose);
}

void to_c(const FramePoses& value, showme_v2_ElementPoses& out) {
  out.demonstration = copy_string(value.demonstration);
  out.frame = value.frame;
  out.time_s = value.time_s;
  out.end_of_stream = value.end_of_stream;
  fill_sequence(out.elements, value.elements, to_c_element<ElementPose, showme_v2_ElementPose>());
}

void from_c(const showme_v2_ElementPoses& value, FramePoses& out) {
  out.demonstration = read_string(value.demonstration);
  out.frame = value.frame;
  out.time_s = value.time_s;
  out.end_of_stream = value.end_of_stream;
  out.elements = read_sequence<ElementPose>(value.elements, from_c_element<showme_v2_ElementPose, ElementPose>());
}

void to_c(const SceneNode& value, showme_v2_SceneNode& out) {
  out.name = copy_string(value.name);
  out.kind = enum_to_c<showme_v2_NodeKind>(value.kind);
  to_c(value.pose, out.pose_in_table);
  fill_strings(out.members, value.members);
}

void from_c(const showme_v2_SceneNode& value, SceneNode& out) {
  out.name = read_string(value.name);
  out.kind = enum_from_c<NodeKind>(value.kind, 3, "NodeKind");
  from_c(value.pose_in_table, out.pose);
  out.members = read_strings(value.members);
}

void to_c(const HoEdge& value, showme_v2_HoEdge& out) {
  out.hand = copy_string(value.hand);
  out.target = copy_string(value.target);
  out.type = enum_to_c<showme_v2_HoType>(value.type);
  out.mi = value.mi;
}

void from_c(const showme_v2_HoEdge& value, HoEdge& out) {
  out.hand = read_string(value.hand);
  out.target = read_string(value.target);
  out.type = enum_from_c<HoType>(value.type, 2, "HoType");
  out.mi = value.mi;
}

void to_c(const OoEdge& value, showme_v2_OoEdge& out) {
  out.source = copy_string(value.source);
  out.target = copy_string(value.target);
  out.type = enum_to_c<showme_v2_OoType>(value.type);
}

void from_c(const showme_v2_OoEdge& value, OoEdge& out) {
  out.source = read_string(value.source);
  out.target = read_string(value.target);
  out.type = enum_from_c<OoType>(value.type, 3, "OoType");
}

void to_c(const SceneGraph& value, showme_v2_SceneGraph& out) {
  out.demonstration = copy_string(value.demonstration);
  out.hand = copy_string(value.hand);
  out.frame = value.frame;
  out.time_s = value.time_s;
  out.graph_topology = enum_to_c<showme_v2_Topology>(value.topology);
  fill_sequence(out.nodes, value.nodes, to_c_element<SceneNode, showme_v2_SceneNode>());
  to_c(value.ho, out.ho);
  std::vector<OoEdge> oo;
  if (value.oo) oo.push_back(*value.oo);
  fill_sequence(out.oo, oo, to_c_element<OoEdge, showme_v2_OoEdge>());
}

void from_c(const showme_v2_SceneGraph& value, SceneGraph& out) {
  out.demonstration = read_string(value.demonstration);
  out.hand = read_string(value.hand);
  out.frame = value.frame;
  out.time_s = value.time_s;
  out.topology = enum_from_c<Topology>(value.graph_topology, 4, "Topology");
  out.nodes = read_sequence<SceneNode>(value.nodes, from_c_element<showme_v2_SceneNode, SceneNode>());
  from_c(value.ho, out.ho);
  out.oo.reset();
  if (value.oo._length > 0) from_c(value.oo._buffer[0], out.oo.emplace());
}

void to_c(const InteractionUnit& value, showme_v2_InteractionUnit& out) {
  out.start_frame = value.start_frame;
  out.end_frame = value.end_frame;
  out.kind = enum_to_c<showme_v2_UnitKind>(value.kind);
  out.object_name = copy_string(value.object);
  fill_strings(out.unity, value.unity);
  out.background = copy_string(value.background.value_or(std::string()));
  out.oo = enum_to_c<showme_v2_OoType>(value.oo);
  out.complexity = value.complexity;
}

void from_c(const showme_v2_InteractionUnit& value, InteractionUnit& out) {
  out.start_frame = value.start_frame;
  out.end_frame = value.end_frame;
  out.kind = enum_from_c<UnitKind>(value.kind, 3, "UnitKind");
  out.object = read_string(value.object_name);
  out.unity = read_strings(value.unity);
  std::string background = read_string(value.background);
  out.background = background.empty() ? std::nullopt : std::optional<std::string>(std::move(background));
  out.oo = enum_from_c<OoType>(value.oo, 3, "OoType");
  out.complexity = value.complexity;
}

void to_c(const Primitive& value, showme_v2_Primitive& out) {
  out.type = enum_to_c<showme_v2_PrimitiveType>(value.type);
  out.object_name = copy_string(value.object);
  out.target = copy_string(value.target);
  out.has_relative_pose = value.relative_pose.has_value();
  to_c(value.relative_pose.value_or(Pose{}), out.relative_pose);
  fill_sequence(out.pattern, value.pattern, to_c_element<Pose, showme_v2_Pose>());
}

void from_c(const showme_v2_Primitive& value, Primitive& out) {
  out.type = enum_from_c<PrimitiveType>(value.type, 5, "PrimitiveType");
  out.object = read_string(value.object_name);
  out.target = read_string(value.target);
  out.relative_pose.reset();
  if (value.has_relative_pose) from_c(value.relative_pose, out.relative_pose.emplace());
  out.pattern = read_sequence<Pose>(value.pattern, from_c_element<showme_v2_Pose, Pose>());
}

void to_c(const Activity& value, showme_v2_Activity& out) {
  out.start_frame = value.start_frame;
  out.end_frame = value.end_frame;
  out.hand = copy_string(value.hand);
  out.object_name = copy_string(value.object);
  fill_sequence(out.units, value.units, to_c_element<InteractionUnit, showme_v2_InteractionUnit>());
  fill_sequence(out.primitives, value.primitives, to_c_element<Primitive, showme_v2_Primitive>());
}

void from_c(const showme_v2_Activity& value, Activity& out) {
  out.start_frame = value.start_frame;
  out.end_frame = value.end_frame;
  out.hand = read_string(value.hand);
  out.object = read_string(value.object_name);
  out.units = read_sequence<InteractionUnit>(value.units, from_c_element<showme_v2_InteractionUnit, InteractionUnit>());
  out.primitives = read_sequence<Primitive>(value.primitives, from_c_element<showme_v2_Primitive, Primitive>());
}

void to_c(const Segmentation& value, showme_v2_Segmentation& out) {
  out.demonstration = copy_string(value.demonstration);
  out.fps = value.fps;
  out.frames = value.frames;
  fill_sequence(out.activities, value.activities, to_c_element<Activity, showme_v2_Activity>());
}

void from_c(const showme_v2_Segmentation& value, Segmentation& out) {
  out.demonstration = read_string(value.demonstration);
  out.fps = value.fps;
  out.frames = value.frames;
  out.activities = read_sequence<Activity>(value.activities, from_c_element<showme_v2_Activity, Activity>());
}

void to_c(const ActivityPlan& value, showme_v2_ActivityPlan& out) {
  out.hand = copy_string(value.hand);
  out.object_name = copy_string(value.object);
  fill_sequence(out.primitives, value.primitives, to_c_element<Primitive, showme_v2_Primitive>());
}

void from_c(const showme_v2_ActivityPlan& value, ActivityPlan& out) {
  out.hand = read_string(value.hand);
  out.object = read_string(value.object_name);
  out.primitives = read_sequence<Primitive>(value.primitives, from_c_element<showme_v2_Primitive, Primitive>());
}

void to_c(const TaskPlan& value, showme_v2_TaskPlan& out) {
  out.demonstration = copy_string(value.demonstration);
  out.behavior_tree_xml = copy_string(value.behavior_tree_xml);
  fill_sequence(out.activities, value.activities, to_c_element<ActivityPlan, showme_v2_ActivityPlan>());
}

void from_c(const showme_v2_TaskPlan& value, TaskPlan& out) {
  out.demonstration = read_string(value.demonstration);
  out.behavior_tree_xml = read_string(value.behavior_tree_xml);
  out.activities =
      read_sequence<ActivityPlan>(value.activities, from_c_element<showme_v2_ActivityPlan, ActivityPlan>());
}

void to_c(const JointTrajectoryPoint& value, showme_v2_JointTrajectoryPoint& out) {
  out.time_from_start = value.time_from_start;
  fill_doubles(out.positions, value.positions);
  fill_doubles(out.velocities, value.velocities);
  fill_doubles(out.accelerations, value.accelerations);
}

void from_c(const showme_v2_JointTrajectoryPoint& value, JointTrajectoryPoint& out) {
  out.time_from_start = value.time_from_start;
  out.positions = read_doubles(value.positions);
  out.velocities = read_doubles(value.velocities);
  out.accelerations = read_doubles(value.accelerations);
}

void to_c(const JointTrajectory& value, showme_v2_JointTrajectory& out) {
  fill_strings(out.joint_names, value.joint_names);
  fill_sequence(out.points, value.points, to_c_element<JointTrajectoryPoint, showme_v2_JointTrajectoryPoint>());
}

void from_c(const showme_v2_JointTrajectory& value, JointTrajectory& out) {
  out.joint_names = read_strings(value.joint_names);
  out.points = read_sequence<JointTrajectoryPoint>(
      value.points, from_c_element<showme_v2_JointTrajectoryPoint, JointTrajectoryPoint>());
}

void to_c(const TrajectoryCommand& value, showme_v2_TrajectoryCommand& out) {
  out.robot = copy_string(value.robot);
  out.id = value.id;
  to_c(value.trajectory, out.trajectory);
}

void from_c(const showme_v2_TrajectoryCommand& value, TrajectoryCommand& out) {
  out.robot = read_string(value.robot);
  out.id = value.id;
  from_c(value.trajectory, out.trajectory);
}

void to_c(const TrajectoryResult& value, showme_v2_TrajectoryResult& out) {
  out.robot = copy_string(value.robot);
  out.id = value.id;
  out.outcome = enum_to_c<showme_v2_TrajectoryOutcome>(value.outcome);
  out.message = copy_string(value.message);
}

void from_c(const showme_v2_TrajectoryResult& value, TrajectoryResult& out) {
  out.robot = read_string(value.robot);
  out.id = value.id;
  out.outcome = enum_from_c<TrajectoryOutcome>(value.outcome, 4, "TrajectoryOutcome");
  out.message = read_string(value.message);
}

void to_c(const JointState& value, showme_v2_JointState& out) {
  out.robot = copy_string(value.robot);
  out.time_s = value.time_s;
  fill_strings(out.names, value.names);
  fill_doubles(out.positions, value.positions);
  fill_doubles(out.velocities, value.velocities);
  out.gripper_width = value.gripper_width;
}

void from_c(const showme_v2_JointState& value, JointState& out) {
  out.robot = read_string(value.robot);
  out.time_s = value.time_s;
  out.names = read_strings(value.names);
  out.positions = read_doubles(value.positions);
  out.velocities = read_doubles(value.velocities);
  out.gripper_width = value.gripper_width;
}

void to_c(const GripperCommand& value, showme_v2_GripperCommand& out) {
  out.robot = copy_string(value.robot);
  out.id = value.id;
  out.action = enum_to_c<showme_v2_GripperAction>(value.action);
  out.width = value.width;
  out.speed = value.speed;
  out.force = value.force;
}

void from_c(const showme_v2_GripperCommand& value, GripperCommand& out) {
  out.robot = read_string(value.robot);
  out.id = value.id;
  out.action = enum_from_c<GripperAction>(value.action, 2, "GripperAction");
  out.width = value.width;
  out.speed = value.speed;
  out.force = value.force;
}

void to_c(const SceneObject& value, showme_v2_SceneObject& out) {
  out.name = copy_string(value.name);
  out.shape = enum_to_c<showme_v2_ShapeType>(value.shape);
  for (std::size_t i = 0; i < 3; ++i) out.dimensions[i] = value.dimensions[i];
  to_c(value.pose, out.placement);
}

void from_c(const showme_v2_SceneObject& value, SceneObject& out) {
  out.name = read_string(value.name);
  out.shape = enum_from_c<ShapeType>(value.shape, 3, "ShapeType");
  for (std::size_t i = 0; i < 3; ++i) out.dimensions[i] = value.dimensions[i];
  from_c(value.placement, out.pose);
}

void to_c(const PlanRequest& value, showme_v2_PlanRequest& out) {
  fill_doubles(out.start_positions, value.start_positions);
  out.start_gripper_width = value.start_gripper_width;
  out.goal_kind = enum_to_c<showme_v2_GoalKind>(value.goal_kind);
  fill_doubles(out.goal_positions, value.goal_positions);
  to_c(value.goal_pose, out.goal_pose);
  to_c(value.goal_primitive, out.goal_primitive);
  fill_sequence(out.scene, value.scene, to_c_element<SceneObject, showme_v2_SceneObject>());
  std::vector<SceneObject> attached;
  if (value.attached_object) attached.push_back(*value.attached_object);
  fill_sequence(out.attached_object, attached, to_c_element<SceneObject, showme_v2_SceneObject>());
  fill_strings(out.allowed_contacts, value.allowed_contacts);
  out.planner = copy_string(value.planner);
  out.time_limit_s = value.time_limit_s;
  out.velocity_scaling = value.velocity_scaling;
  out.acceleration_scaling = value.acceleration_scaling;
}

void from_c(const showme_v2_PlanRequest& value, PlanRequest& out) {
  out.start_positions = read_doubles(value.start_positions);
  out.start_gripper_width = value.start_gripper_width;
  out.goal_kind = enum_from_c<GoalKind>(value.goal_kind, 3, "GoalKind");
  out.goal_positions = read_doubles(value.goal_positions);
  from_c(value.goal_pose, out.goal_pose);
  from_c(value.goal_primitive, out.goal_primitive);
  out.scene = read_sequence<SceneObject>(value.scene, from_c_element<showme_v2_SceneObject, SceneObject>());
  out.attached_object.reset();
  if (value.attached_object._length > 0) from_c(value.attached_object._buffer[0], out.attached_object.emplace());
  out.allowed_contacts = read_strings(value.allowed_contacts);
  out.planner = read_string(value.planner);
  out.time_limit_s = value.time_limit_s;
  out.velocity_scaling = value.velocity_scaling;
  out.acceleration_scaling = value.acceleration_scaling;
}

void to_c(const PlanReply& value, showme_v2_PlanReply& out) {
  out.status = enum_to_c<showme_v2_PlanStatus>(value.status);
  out.message = copy_string(value.message);
  to_c(value.trajectory, out.trajectory);
  out.gripper_width = value.gripper_width;
  out.planning_time_s = value.planning_time_s;
  out.simplification_time_s = value.simplification_time_s;
  out.parameterization_time_s = value.parameterization_time_s;
}

void from_c(const showme_v2_PlanReply& value, PlanReply& out) {
  out.status = enum_from_c<PlanStatus>(value.status, 7, "PlanStatus");
  out.message = read_string(value.message);
  from_c(value.trajectory, out.trajectory);
  out.gripper_width = value.gripper_width;
  out.planning_time_s = value.planning_time_s;
  out.simplification_time_s = value.simplification_time_s;
  out.parameterization_time_s = value.parameterization_time_s;
}

void to_c(const NodeStatus& value, showme_v2_NodeStatus& out) {
  out.demonstration = copy_string(value.demonstration);
  out.node_id = value.node_id;
  out.node_name = copy_string(value.node_name);
  out.node_type = copy_string(value.node_type);
  out.state = enum_to_c<showme_v2_NodeState>(value.state);
  out.reason = copy_string(value.reason);
  out.time_s = value.time_s;
}

void from_c(const showme_v2_NodeStatus& value, NodeStatus& out) {
  out.demonstration = read_string(value.demonstration);
  out.node_id = value.node_id;
  out.node_name = read_string(value.node_name);
  out.node_type = read_string(value.node_type);
  out.state = enum_from_c<NodeState>(value.state, 4, "NodeState");
  out.reason = read_string(value.reason);
  out.time_s = value.time_s;
}

// One memcpy each way: a per-element loop over 64 KiB of octets would be the conversion's cost.
void to_c(const Ping& value, showme_v2_Ping& out) {
  out.stream = value.stream;
  out.counter = value.counter;
  const auto length = static_cast<std::uint32_t>(value.payload.size());
  out.payload._maximum = length;
  out.payload._length = length;
  out.payload._release = true;
  out.payload._buffer = nullptr;
  if (length == 0) return;
  out.payload._buffer = static_cast<std::uint8_t*>(dds_alloc(length));
  std::memcpy(out.payload._buffer, value.payload.data(), length);
}

void from_c(const showme_v2_Ping& value, Ping& out) {
  out.stream = value.stream;
  out.counter = value.counter;
  if (value.payload._length == 0) {
    out.payload.clear();
  } else {
    out.payload.assign(value.payload._buffer, value.payload._buffer + value.payload._length);
  }
}

}  // namespace showme::dds
