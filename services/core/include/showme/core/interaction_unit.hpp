// An interaction unit: a maximal run of frames of one hand whose scene graphs show the same
// interaction (docs/algorithm.md, "Interaction units"); services/segmentation cuts them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "showme/core/scene_graph.hpp"

namespace showme {

enum class UnitKind { kIdle, kHO, kHOO };

struct InteractionUnit {
  std::uint64_t start_frame{0};
  std::uint64_t end_frame{0};
  UnitKind kind{UnitKind::kIdle};
  std::string object;
  std::vector<std::string> unity;
  std::optional<std::string> background;
  OoType oo{OoType::kNone};
  bool complexity{false};
  friend bool operator==(const InteractionUnit&, const InteractionUnit&) = default;
};

}  // namespace showme
