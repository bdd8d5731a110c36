// The robot program of one demonstration: its Behavior Tree as BehaviorTree.CPP v4 XML and the
// same primitives in structured form, one list per activity in execution order.
#pragma once

#include <string>
#include <vector>

#include "showme/core/segmentation.hpp"

namespace showme {

struct ActivityPlan {
  std::string hand;
  std::string object;
  std::vector<Primitive> primitives;
  friend bool operator==(const ActivityPlan&, const ActivityPlan&) = default;
};

struct TaskPlan {
  std::string demonstration;
  std::string behavior_tree_xml;
  std::vector<ActivityPlan> activities;
  friend bool operator==(const TaskPlan&, const TaskPlan&) = default;
};

}  // namespace showme
