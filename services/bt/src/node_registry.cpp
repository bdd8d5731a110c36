#include "showme/bt/node_registry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "showme/core/error.hpp"

namespace showme::bt {
namespace {

NodeRegistry make_default_registry() {
  constexpr auto kName = PortType::kObjectName;
  constexpr auto kPose = PortType::kPose;
  constexpr auto kPoseList = PortType::kPoseList;
  constexpr bool kRequired = true;
  constexpr bool kOptional = false;
  using Field = PrimitiveField;

  NodeRegistry registry;
  registry.register_node(make_primitive_node_model(
      "MoveTo", PrimitiveType::kMoveTo,
      {{"target", kName, "Object to move to (the reference of relative_pose)", kRequired, Field::kTarget},
       {"object", kName, "Object held while moving; omitted when approaching a grasp", kOptional, Field::kObject},
       {"relative_pose", kPose,
        "Demonstrated transform x;y;z;qx;qy;qz;qw: hand w.r.t. target for a grasp, held object "
        "w.r.t. target for a placement",
        kRequired, Field::kRelativePose}}));
  registry.register_node(make_primitive_node_model("Grasp", PrimitiveType::kGrasp,
                                                   {{"object", kName, "Object to grasp", kRequired, Field::kObject}}));
  registry.register_node(make_primitive_node_model(
      "Release", PrimitiveType::kRelease, {{"object", kName, "Object to release", kRequired, Field::kObject}}));
  registry.register_node(make_primitive_node_model(
      "MovePattern", PrimitiveType::kMovePattern,
      {{"object", kName, "Object held while following the pattern", kRequired, Field::kObject},
       {"target", kName, "Object the pattern is relative to", kRequired, Field::kTarget},
       {"pattern", kPoseList,
        "Demonstrated path of the held object w.r.t. target: poses x;y;z;qx;qy;qz;qw separated "
        "by '|'",
        kRequired, Field::kPattern}}));
  registry.register_node(make_primitive_node_model(
      "MoveAway", PrimitiveType::kMoveAway,
      {{"object", kName, "Object held, put down away from any background object", kRequired, Field::kObject},
       {"release_pose", kPose, "Demonstrated release pose x;y;z;qx;qy;qz;qw of the held object", kRequired,
        Field::kRelativePose}}));
  return registry;
}

}  // namespace

void NodeRegistry::register_node(NodeModel model) {
  if (!model.build || !model.read) {
    throw Error(fmt::format("node model {} needs both a builder and a reader", model.id));
  }
  if (find(model.id) != nullptr) {
    throw Error(fmt::format("node {} is already registered", model.id));
  }
  const auto same_primitive = [&](const NodeModel& other) { return other.primitive == model.primitive; };
  if (std::any_of(models_.begin(), models_.end(), same_primitive)) {
    throw Error(
        fmt::format("node {}: {} primitives already have a node", model.id, primitive_type_name(model.primitive)));
  }
  models_.push_back(std::move(model));
}

const NodeModel* NodeRegistry::find(std::string_view id) const {
  const auto found =
      std::find_if(models_.begin(), models_.end(), [&](const NodeModel& model) { return model.id == id; });
  return found == models_.end() ? nullptr : &*found;
}

const NodeModel& NodeRegistry::model_for(PrimitiveType type) const {
  const auto found =
      std::find_if(models_.begin(), models_.end(), [&](const NodeModel& model) { return model.primitive == type; });
  if (found == models_.end()) {
    throw InvalidInputError(fmt::format("no Behavior Tree node builds {} primitives", primitive_type_name(type)));
  }
  return *found;
}

const NodeRegistry& default_node_registry() {
  static const NodeRegistry registry = make_default_registry();
  return registry;
}

}  // namespace showme::bt
