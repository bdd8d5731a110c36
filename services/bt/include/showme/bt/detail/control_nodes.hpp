// BehaviorTree.CPP's built-in control nodes that take no ports, which the writer and the loader
// accept without a <TreeNodesModel> entry.
#pragma once

#include <array>
#include <string_view>

namespace showme::bt::detail {

inline constexpr std::array<std::string_view, 5> kControlNodes = {"Sequence", "SequenceWithMemory", "ReactiveSequence",
                                                                  "Fallback", "ReactiveFallback"};

[[nodiscard]] inline bool is_control_node(std::string_view kind) {
  for (const auto control : kControlNodes) {
    if (control == kind) {
      return true;
    }
  }
  return false;
}

}  // namespace showme::bt::detail
