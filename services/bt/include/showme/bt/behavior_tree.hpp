// showme's own Behavior Tree: the plain structure a task plan becomes and a BehaviorTree.CPP v4
// XML file is read back into. It holds no behaviour; BehaviorTree.CPP (or Groot2) executes the XML.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace showme::bt {

// One input port set on a node: the XML attribute `name="value"`, value as text.
struct Port {
  std::string name;
  std::string value;
  friend bool operator==(const Port&, const Port&) = default;
};

// `kind` is the BehaviorTree.CPP registration ID ("Sequence", "MoveTo", ...), which is also the
// XML element name; an empty `name` means the attribute is absent (BT.CPP then shows the ID).
// `ports` keep the XML attribute order, so a written and re-read tree compares equal.
struct TreeNode {
  std::string kind;
  std::string name;
  std::vector<Port> ports;
  std::vector<TreeNode> children;

  // The value of port `port_name`, or nullptr when the node does not set it.
  [[nodiscard]] const std::string* find_port(std::string_view port_name) const;

  friend bool operator==(const TreeNode&, const TreeNode&) = default;
};

// One <BehaviorTree ID="..."> and its single root node.
struct BehaviorTree {
  std::string id;
  TreeNode root;
  friend bool operator==(const BehaviorTree&, const BehaviorTree&) = default;
};

}  // namespace showme::bt
