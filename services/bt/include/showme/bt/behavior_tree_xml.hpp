// A BehaviorTree in BehaviorTree.CPP v4 XML (<root BTCPP_format="4">, one <BehaviorTree>, one
// <TreeNodesModel> in the Groot2 format) and the loader that reads and validates such a file.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "showme/bt/behavior_tree.hpp"
#include "showme/bt/node_registry.hpp"

namespace showme::bt {

// <TreeNodesModel> declares every node of `registry`, used or not, so Groot2 can add any of them.
// Throws showme::InvalidInputError for a tree the loader would reject (unknown node, unknown or
// missing port, unparsable pose, a control node without children): nothing unloadable is written.
[[nodiscard]] std::string to_xml(const BehaviorTree& tree, const NodeRegistry& registry = default_node_registry());

// Checks what BT.CPP checks when it loads a file, plus what showme's nodes need: root element
// <root BTCPP_format="4">, exactly one <BehaviorTree> (matching main_tree_to_execute if given) and
// one <TreeNodesModel>; every node a built-in control node or declared there (as declared by
// `registry`); only declared ports, required ones present, pose ports parsable. Throws
// showme::InvalidInputError "<source_name>:<line>: <problem>".
[[nodiscard]] BehaviorTree load_behavior_tree(std::string_view xml, std::string_view source_name,
                                              const NodeRegistry& registry = default_node_registry());

// Throws showme::InvalidInputError also when the file cannot be read.
[[nodiscard]] BehaviorTree load_behavior_tree_file(const std::filesystem::path& path,
                                                   const NodeRegistry& registry = default_node_registry());

}  // namespace showme::bt
