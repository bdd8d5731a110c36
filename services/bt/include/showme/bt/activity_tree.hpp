// The Behavior Tree of a task plan (docs/algorithm.md, "Behavior Tree"): a root Sequence of one
// Sequence per activity, one action node per primitive in order; and the activities recovered from
// such a tree.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "showme/bt/behavior_tree.hpp"
#include "showme/bt/node_registry.hpp"
#include "showme/core/task_plan.hpp"

namespace showme::bt {

inline constexpr std::string_view kDefaultTreeId = "showme_task";

// BT.CPP v4 rejects attributes that are not ports on its built-in Sequence, so an activity's hand
// and object live in the Sequence's name: "activity_<n>(<hand>, <object>)", n counting from 1.
[[nodiscard]] std::string activity_sequence_name(std::size_t number, const ActivityPlan& activity);

// Throws showme::InvalidInputError for no activities or an activity without primitives (BT.CPP
// rejects a control node without children), a hand or object name that is empty or contains one
// of "(),", control characters, or a primitive its node cannot carry (NodeModel::build).
[[nodiscard]] BehaviorTree build_behavior_tree(const std::vector<ActivityPlan>& activities,
                                               std::string tree_id = std::string(kDefaultTreeId),
                                               const NodeRegistry& registry = default_node_registry());

// The inverse: hand and object from each activity Sequence's name, primitives from its actions.
// Throws showme::InvalidInputError, naming the node, for a tree not of that shape.
[[nodiscard]] std::vector<ActivityPlan> activities_of(const BehaviorTree& tree,
                                                      const NodeRegistry& registry = default_node_registry());

}  // namespace showme::bt
