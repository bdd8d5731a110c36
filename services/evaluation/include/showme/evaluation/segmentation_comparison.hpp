// Whether a segmentation says what its ground truth says — the same activities with the same
// primitives in order, poses ignored (the paper's criterion: any other segmentation gives a wrong
// Behavior Tree) — and how far each activity's boundaries are off.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "showme/core/segmentation.hpp"

namespace showme::evaluation {

struct Comparison {
  // Same number of activities; each pair has the same held object (and hand, where both name
  // one) and primitive lists equal in type, object and target, in order.
  bool success{false};
  // Empty on success; otherwise the first point where `got` departs from `expected`, e.g.
  // "activity 2 (cup_2), primitive 3: expected move_to(cup_2, tray), got move_away(cup_2)".
  std::string first_difference;
  // |start - start| and |end - end| in frames for every matched activity pair (see
  // match_activities), two entries per pair, in ground-truth order.
  std::vector<std::uint64_t> boundary_errors_frames;
};

// Pairs (expected index, got index). With equal counts, activities pair by position; otherwise
// each expected activity takes the unused predicted activity of the same object that overlaps it
// most in frames (none: unmatched), so boundary errors still mean something when an activity is
// split or missing.
struct ActivityMatch {
  std::size_t expected;
  std::size_t got;
};
[[nodiscard]] std::vector<ActivityMatch> match_activities(const Segmentation& expected, const Segmentation& got);

[[nodiscard]] Comparison compare_segmentations(const Segmentation& expected, const Segmentation& got);

// "move_to(cup)", "grasp(cup)", "move_to(cup, tray)", "move_pattern(sponge, cooker)", ...
[[nodiscard]] std::string describe_primitive(const Primitive& primitive);
// Whether two primitives are the same action: type, object and target (poses and paths ignored).
[[nodiscard]] bool same_action(const Primitive& a, const Primitive& b);

}  // namespace showme::evaluation
