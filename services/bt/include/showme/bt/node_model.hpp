// The model of one custom action node, in the manner of BehaviorTree.CPP's TreeNodeManifest: its
// ID, its declared input ports, and the builder that makes the node from a showme::Primitive.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "showme/bt/behavior_tree.hpp"
#include "showme/core/segmentation.hpp"

namespace showme::bt {

enum class PortType { kObjectName, kPose, kPoseList };

// The C++ type BT.CPP would declare for the port (the `type` of <input_port>).
[[nodiscard]] std::string_view port_type_name(PortType type);

// The member of showme::Primitive a port carries.
enum class PrimitiveField { kObject, kTarget, kRelativePose, kPattern };

// A required port must be present and non-empty; an optional one is omitted when empty, and
// <TreeNodesModel> declares it with an empty default (BT.CPP's XSD requires every port without one).
struct PortModel {
  std::string name;
  PortType type{PortType::kObjectName};
  std::string description;
  bool required{true};
  PrimitiveField field{PrimitiveField::kObject};
};

// `build` throws showme::InvalidInputError for a primitive of another type, a required field that
// is empty, or a field the node has no port for (it would be lost silently). `read` is its inverse
// and throws showme::InvalidInputError (message without location) for an unknown port, a missing
// required one or a value that does not parse.
struct NodeModel {
  std::string id;
  PrimitiveType primitive{PrimitiveType::kMoveTo};
  std::vector<PortModel> ports;
  std::function<TreeNode(const Primitive&)> build;
  std::function<Primitive(const TreeNode&)> read;

  [[nodiscard]] const PortModel* find_port(std::string_view port_name) const;
};

// A model whose builder and reader map each port to its PrimitiveField, and name the node after
// the primitive in the paper's notation (primitive_notation), e.g. "move_pattern(bottle, scanner)".
[[nodiscard]] NodeModel make_primitive_node_model(std::string id, PrimitiveType primitive,
                                                  std::vector<PortModel> ports);

// "move_to", "grasp", ... as segmentation.json spells the primitive types (docs/formats.md).
[[nodiscard]] std::string_view primitive_type_name(PrimitiveType type);

}  // namespace showme::bt
