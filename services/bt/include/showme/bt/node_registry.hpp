// The custom action nodes showme's trees use, registered by ID as in BehaviorTree.CPP's
// BehaviorTreeFactory; the writer declares them in <TreeNodesModel>, the loader checks against
// them.
#pragma once

#include <string_view>
#include <vector>

#include "showme/bt/node_model.hpp"

namespace showme::bt {

class NodeRegistry {
 public:
  // Throws showme::Error for an ID or primitive type already registered, or a model without a
  // builder or reader: one primitive type must map to one node, or build and read would disagree.
  void register_node(NodeModel model);

  // nullptr when no node of that ID is registered.
  [[nodiscard]] const NodeModel* find(std::string_view id) const;
  // Throws showme::InvalidInputError when no node builds that primitive type.
  [[nodiscard]] const NodeModel& model_for(PrimitiveType type) const;
  // In registration order, which is the order of <TreeNodesModel>.
  [[nodiscard]] const std::vector<NodeModel>& models() const { return models_; }

 private:
  std::vector<NodeModel> models_;
};

// MoveTo, Grasp, Release, MovePattern, MoveAway with their ports (docs/algorithm.md, "Behavior Tree").
[[nodiscard]] const NodeRegistry& default_node_registry();

}  // namespace showme::bt
