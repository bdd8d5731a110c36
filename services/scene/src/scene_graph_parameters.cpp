#include "showme/scene/scene_graph_parameters.hpp"

#include <fmt/format.h>

#include <cmath>

#include "showme/core/error.hpp"

namespace showme::scene {
namespace {

void require_positive(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InvalidInputError(fmt::format("parameter {} = {} must be a positive number", name, value));
  }
}

}  // namespace

void SceneGraphParameters::validate() const {
  if (!std::isfinite(epsilon_mi_bits) || epsilon_mi_bits < 0.0) {
    throw InvalidInputError(fmt::format("parameter epsilon_mi_bits = {} must be a number >= 0", epsilon_mi_bits));
  }
  require_positive(hand_object_distance, "hand_object_distance");
  require_positive(object_object_distance, "object_object_distance");
  require_positive(same_direction_degrees, "same_direction_degrees");
  require_positive(frame_rate_hz, "frame_rate_hz");
  if (same_direction_degrees > 180.0) throw InvalidInputError("parameter same_direction_degrees must be at most 180");
  if (!std::isfinite(minimum_displacement) || minimum_displacement < 0.0) {
    throw InvalidInputError(fmt::format("parameter minimum_displacement = {} must be >= 0", minimum_displacement));
  }
}

}  // namespace showme::scene
