// What the decisions of one hand's scene graph share: what frame k-1 decided, which the rules of
// frame k refer back to, and the inputs every rule looks at.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "showme/core/scene_graph.hpp"
#include "showme/scene/interaction_signals.hpp"
#include "showme/scene/scene_graph_builder.hpp"
#include "showme/scene/scene_graph_parameters.hpp"

namespace showme::scene::detail {

// The decisions of one frame for the hand.
struct HandState {
  std::optional<std::size_t> held;  // o_m
  HoType ho_type{HoType::kManipulation};
  std::vector<std::size_t> unity;  // members, held first; just {held} without a unity
  std::optional<std::size_t> background;
  OoType oo_type{OoType::kNone};
};

struct Candidate {
  std::size_t object;
  double distance;
};

[[nodiscard]] bool contains(const std::vector<std::size_t>& values, std::size_t value);

// Nearest first; candidates at the same distance keep scene order.
void sort_by_distance(std::vector<Candidate>& candidates);

// The inputs of one hand's decisions, for the whole demonstration.
struct HandContext {
  const InteractionSignals& signals;
  std::size_t hand;
  const SceneGraphParameters& parameters;
  const ObjectSizes& object_sizes;

  // Robust mode: the hand is over the object's box footprint grown by footprint_margin (false
  // for an object of unknown size).
  [[nodiscard]] bool under_hand(std::size_t object, Frame frame) const;
  [[nodiscard]] double footprint_area(std::size_t object) const;
};

}  // namespace showme::scene::detail
