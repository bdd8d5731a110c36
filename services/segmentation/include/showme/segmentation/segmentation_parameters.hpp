// The parameters of the segmentation and its primitives, with their defaults (docs/algorithm.md,
// "Parameters").
#pragma once

namespace showme::segmentation {

struct SegmentationParameters {
  // Interaction complexity: MI_ho counts as monotone decreasing over an HOO unit while it never
  // rises more than this above the lowest value seen so far in the unit (bits).
  double complexity_tolerance_bits{0.25};
  double frame_rate_hz{30.0};
  // Every how many frames a move_pattern keeps a pose of the demonstrated path (1 = all).
  int pattern_stride{3};

  // Robust mode (off in the paper's mode). An HOO unit is significant only if the held object
  // slows below settle_speed_m_s somewhere in it — placed, pressed, or turning back in a stroke —
  // so an object carried past another at any steady pace stays a passing OO. Speeds are taken
  // over +-speed_span_frames.
  bool require_settling{false};
  double settle_speed_m_s{0.05};
  int speed_span_frames{5};
  // Robust mode: an interaction unit shorter than this between two idle periods is a flicker of
  // the measures at the edge of a threshold, not an activity (0 keeps every unit).
  int minimum_unit_frames{0};
  // Robust mode: complexity is judged over the unit's manipulation frames only. The contact-only
  // frames at the end of a placement are the hand letting go; MI_ho rises there as the hand
  // moves off a resting object, which is not a pattern traced with the object.
  bool complexity_over_manipulation_only{false};

  // Throws showme::InvalidInputError naming the first unusable parameter.
  void validate() const;
};

}  // namespace showme::segmentation
