#include "showme/segmentation/segmentation_parameters.hpp"

#include <fmt/format.h>

#include <cmath>

#include "showme/core/error.hpp"

namespace showme::segmentation {

void SegmentationParameters::validate() const {
  if (!std::isfinite(complexity_tolerance_bits) || complexity_tolerance_bits < 0.0) {
    throw InvalidInputError(
        fmt::format("parameter complexity_tolerance_bits = {} must be >= 0", complexity_tolerance_bits));
  }
  if (!std::isfinite(frame_rate_hz) || frame_rate_hz <= 0.0) {
    throw InvalidInputError(fmt::format("parameter frame_rate_hz = {} must be positive", frame_rate_hz));
  }
  if (!std::isfinite(settle_speed_m_s) || settle_speed_m_s < 0.0) {
    throw InvalidInputError(fmt::format("parameter settle_speed_m_s = {} must be >= 0", settle_speed_m_s));
  }
  if (speed_span_frames < 1)
    throw InvalidInputError(fmt::format("parameter speed_span_frames = {} must be >= 1", speed_span_frames));
  if (minimum_unit_frames < 0) {
    throw InvalidInputError(fmt::format("parameter minimum_unit_frames = {} must be >= 0", minimum_unit_frames));
  }
  if (pattern_stride < 1)
    throw InvalidInputError(fmt::format("parameter pattern_stride = {} must be >= 1", pattern_stride));
}

}  // namespace showme::segmentation
