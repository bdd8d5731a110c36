// The executive's report of each Behavior Tree node as it is ticked.
#pragma once

#include <cstdint>
#include <string>

namespace showme {

enum class NodeState { kIdle, kRunning, kSuccess, kFailure };

struct NodeStatus {
  std::string demonstration;
  std::uint32_t node_id{0};
  std::string node_name;
  std::string node_type;
  NodeState state{NodeState::kIdle};
  std::string reason;
  double time_s{0.0};
  friend bool operator==(const NodeStatus&, const NodeStatus&) = default;
};

}  // namespace showme
