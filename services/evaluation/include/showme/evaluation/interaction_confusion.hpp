// Frame by frame, which kind of interaction the ground truth has and which one a segmentation
// found, counted in a confusion table: a finer view than success, showing whether a method misses
// manipulations, invents them, or confuses carrying with placing.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "showme/core/segmentation.hpp"

namespace showme::evaluation {

// The class of a frame:
// - kHOO: inside an HOO unit of an activity (a hand holds an object near a background object
//   that matters — after the filtering of interaction units every remaining HOO unit has a significant OO);
// - kHO: inside an activity but not in an HOO unit (grasping, carrying, releasing in free space);
// - kIdle: in no activity.
// Where an activity lists no units (the generator's ground truth records only activities and
// primitives, without frames), its frames are HO, except those where the held object is near a
// background object it is placed on or moved along in that activity (a move_to(o, bg) or
// move_pattern(o, bg) target), as `near_background` tells from the noise-free trajectories:
// those are HOO. Without `near_background` such an activity is HO throughout. Units win where
// present. With several hands a frame takes the highest class (HOO > HO > idle).
enum class InteractionClass : std::uint8_t { kIdle = 0, kHO = 1, kHOO = 2 };
inline constexpr std::size_t kInteractionClassCount = 3;

[[nodiscard]] std::string_view to_string(InteractionClass interaction);

// One class per frame, for `frames` frames (frames past the segmentation's end are idle).
using NearBackground =
    std::function<bool(const std::string& object, const std::string& background, std::uint64_t frame)>;
[[nodiscard]] std::vector<InteractionClass> frame_classes(const Segmentation& segmentation, std::uint64_t frames,
                                                          const NearBackground& near_background = {});

class ConfusionTable {
 public:
  // Counts every frame of max(expected.frames, got.frames); `near_background` is for `expected`.
  void add(const Segmentation& expected, const Segmentation& got, const NearBackground& near_background = {});
  void add(InteractionClass expected, InteractionClass got, std::uint64_t frames = 1);
  void merge(const ConfusionTable& other);

  // Frames whose ground truth is `expected` and prediction `got`.
  [[nodiscard]] std::uint64_t count(InteractionClass expected, InteractionClass got) const;
  [[nodiscard]] std::uint64_t total() const;
  // Fraction of frames on the diagonal (0 for an empty table).
  [[nodiscard]] double accuracy() const;
  // Of the frames whose ground truth is `expected`, the fraction predicted as `got`.
  [[nodiscard]] double row_fraction(InteractionClass expected, InteractionClass got) const;

 private:
  std::array<std::array<std::uint64_t, kInteractionClassCount>, kInteractionClassCount> counts_{};
};

}  // namespace showme::evaluation
