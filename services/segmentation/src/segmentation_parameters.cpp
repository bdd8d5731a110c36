#include "showme/segmentation/segmentation_parameters.hpp"

#include <fmt/format.h>

#include <cmath>

#include "showme/core/error.hpp"

namespace showme::segmentation {

void SegmentationParameters::validate() const {
  if (!std::isfinite(complexity_tolerance_bits) || complexity_tolerance_bits < 0.0) {
    throw InvalidInputError(fmt::format("parameter complexity_tolerance_bits = {} must be >= 0", complexity_tolerance_bits));
  }
  if (!std::isfinite(frame_rate_hz) || frame_rate_hz <= 0.0) {
    throw InvalidInputError(fmt::format("parameter frame_rate_hz = {} must be positive", frame_rate_hz));
  }
  if (pattern_stride < 1) throw InvalidInputError(fmt::format("parameter pattern_stride = {} must be >= 1", pattern_stride));
}

}  // namespace showme::segmentation
