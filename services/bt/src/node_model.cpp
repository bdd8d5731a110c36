#include "showme/bt/node_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <utility>

#include "showme/bt/pose_text.hpp"
#include "showme/core/error.hpp"

namespace showme::bt {
namespace {

constexpr std::array<PrimitiveField, 4> kAllFields = {PrimitiveField::kObject, PrimitiveField::kTarget,
                                                      PrimitiveField::kRelativePose, PrimitiveField::kPattern};

std::string_view field_description(PrimitiveField field) {
  switch (field) {
    case PrimitiveField::kObject:
      return "an object";
    case PrimitiveField::kTarget:
      return "a target";
    case PrimitiveField::kRelativePose:
      return "a relative pose";
    case PrimitiveField::kPattern:
      return "a pattern";
  }
  return "a field";
}

bool field_is_set(const Primitive& primitive, PrimitiveField field) {
  switch (field) {
    case PrimitiveField::kObject:
      return !primitive.object.empty();
    case PrimitiveField::kTarget:
      return !primitive.target.empty();
    case PrimitiveField::kRelativePose:
      return primitive.relative_pose.has_value();
    case PrimitiveField::kPattern:
      return !primitive.pattern.empty();
  }
  return false;
}

// The port text of `field`, empty when the primitive leaves it unset.
std::string field_text(const Primitive& primitive, PrimitiveField field) {
  switch (field) {
    case PrimitiveField::kObject:
      return primitive.object;
    case PrimitiveField::kTarget:
      return primitive.target;
    case PrimitiveField::kRelativePose:
      return primitive.relative_pose ? format_pose(*primitive.relative_pose) : std::string();
    case PrimitiveField::kPattern:
      return format_pose_list(primitive.pattern);
  }
  return {};
}

void set_field(Primitive& primitive, const PortModel& port, const std::string& text) {
  // An optional port written empty means "unset", as the builder omits it then.
  if (text.empty()) {
    return;
  }
  switch (port.field) {
    case PrimitiveField::kObject:
      primitive.object = text;
      return;
    case PrimitiveField::kTarget:
      primitive.target = text;
      return;
    case PrimitiveField::kRelativePose:
      primitive.relative_pose = parse_pose(text);
      return;
    case PrimitiveField::kPattern:
      primitive.pattern = parse_pose_list(text);
      return;
  }
}

std::string declared_ports(const std::vector<PortModel>& ports) {
  std::string names;
  for (const auto& port : ports) {
    names += names.empty() ? "" : ", ";
    names += port.name;
  }
  return names;
}

// Checks that the port types can carry their fields, so that a misconfigured model fails at
// registration rather than on the first primitive.
void check_bindings(const std::string& id, const std::vector<PortModel>& ports) {
  for (const auto& port : ports) {
    const bool fits = port.field == PrimitiveField::kRelativePose ? port.type == PortType::kPose
                      : port.field == PrimitiveField::kPattern    ? port.type == PortType::kPoseList
                                                                  : port.type == PortType::kObjectName;
    if (!fits) {
      throw Error(fmt::format("node model {}: port '{}' has a type that cannot carry {}", id, port.name,
                              field_description(port.field)));
    }
    const auto same_field = [&](const PortModel& other) { return other.field == port.field; };
    if (std::count_if(ports.begin(), ports.end(), same_field) != 1) {
      throw Error(fmt::format("node model {}: two ports carry {}", id, field_description(port.field)));
    }
  }
}

}  // namespace

std::string_view port_type_name(PortType type) {
  switch (type) {
    case PortType::kObjectName:
      return "std::string";
    case PortType::kPose:
      return "showme::Pose";
    case PortType::kPoseList:
      return "std::vector<showme::Pose>";
  }
  return "std::string";
}

std::string_view primitive_type_name(PrimitiveType type) {
  switch (type) {
    case PrimitiveType::kMoveTo:
      return "move_to";
    case PrimitiveType::kGrasp:
      return "grasp";
    case PrimitiveType::kRelease:
      return "release";
    case PrimitiveType::kMovePattern:
      return "move_pattern";
    case PrimitiveType::kMoveAway:
      return "move_away";
  }
  return "primitive";
}

const PortModel* NodeModel::find_port(std::string_view port_name) const {
  const auto found =
      std::find_if(ports.begin(), ports.end(), [&](const PortModel& port) { return port.name == port_name; });
  return found == ports.end() ? nullptr : &*found;
}

NodeModel make_primitive_node_model(std::string id, PrimitiveType primitive, std::vector<PortModel> ports) {
  check_bindings(id, ports);
  NodeModel model;
  model.id = std::move(id);
  model.primitive = primitive;
  model.ports = std::move(ports);

  model.build = [id = model.id, primitive, ports = model.ports](const Primitive& source) {
    const auto type_name = primitive_type_name(primitive);
    if (source.type != primitive) {
      throw InvalidInputError(
          fmt::format("{} builds {} primitives, not {}", id, type_name, primitive_type_name(source.type)));
    }
    for (const auto field : kAllFields) {
      const auto bound = [&](const PortModel& port) { return port.field == field; };
      if (field_is_set(source, field) && std::none_of(ports.begin(), ports.end(), bound)) {
        throw InvalidInputError(
            fmt::format("{} carries {}, which {} has no port for", type_name, field_description(field), id));
      }
    }
    TreeNode node;
    node.kind = id;
    std::string arguments;
    for (const auto& port : ports) {
      auto text = field_text(source, port.field);
      if (text.empty()) {
        if (port.required) {
          throw InvalidInputError(fmt::format("{} lacks {} (port '{}' of {} is required)", type_name,
                                              field_description(port.field), port.name, id));
        }
        continue;
      }
      if (port.required && port.type == PortType::kObjectName) {
        arguments += arguments.empty() ? "" : ", ";
        arguments += text;
      }
      node.ports.push_back({port.name, std::move(text)});
    }
    node.name = fmt::format("{}({})", type_name, arguments);
    return node;
  };

  model.read = [id = model.id, primitive, ports = model.ports](const TreeNode& node) {
    if (node.kind != id) {
      throw InvalidInputError(fmt::format("a {} node is not a {}", node.kind, id));
    }
    if (!node.children.empty()) {
      throw InvalidInputError(fmt::format("action node {} must not have children", id));
    }
    Primitive result;
    result.type = primitive;
    for (const auto& port : node.ports) {
      const auto known = std::find_if(ports.begin(), ports.end(),
                                      [&](const PortModel& model_port) { return model_port.name == port.name; });
      if (known == ports.end()) {
        throw InvalidInputError(
            fmt::format("unknown port '{}' on {} (its ports: {})", port.name, id, declared_ports(ports)));
      }
      if (&port.value != node.find_port(port.name)) {
        throw InvalidInputError(fmt::format("port '{}' of {} is set twice", port.name, id));
      }
      try {
        set_field(result, *known, port.value);
      } catch (const InvalidInputError& error) {
        throw InvalidInputError(fmt::format("port '{}' of {}: {}", port.name, id, error.what()));
      }
    }
    for (const auto& port : ports) {
      const auto* value = node.find_port(port.name);
      if (port.required && (value == nullptr || value->empty())) {
        throw InvalidInputError(
            fmt::format("{} required port '{}' of {}", value == nullptr ? "missing" : "empty", port.name, id));
      }
    }
    return result;
  };
  return model;
}

}  // namespace showme::bt
