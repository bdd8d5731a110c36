// The parameters of SPEC §5 that the SPEC leaves to the implementation.
#pragma once

namespace showme::segmentation {

struct SegmentationParameters {
  // Interaction complexity: MI_ho counts as monotone decreasing over an HOO unit while it never
  // rises more than this above the lowest value seen so far in the unit (bits).
  double complexity_tolerance_bits{0.25};
  double frame_rate_hz{30.0};
  // Every how many frames a move_pattern keeps a pose of the demonstrated path (1 = all).
  int pattern_stride{3};

  // Throws showme::InvalidInputError naming the first unusable parameter.
  void validate() const;
};

}  // namespace showme::segmentation
