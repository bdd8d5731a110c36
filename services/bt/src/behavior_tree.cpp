#include "showme/bt/behavior_tree.hpp"

namespace showme::bt {

const std::string* TreeNode::find_port(std::string_view port_name) const {
  for (const auto& port : ports) {
    if (port.name == port_name) {
      return &port.value;
    }
  }
  return nullptr;
}

}  // namespace showme::bt
