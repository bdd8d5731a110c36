// Gap filling of a per-element track (docs/algorithm.md, "Pose tracks and gaps"): up to max_gap
// missing frames between two detections are interpolated, longer gaps stay missing, nothing is
// extrapolated.
#pragma once

#include <optional>
#include <vector>

#include "showme/infotheory/information_parameters.hpp"
#include "showme/infotheory/track.hpp"

namespace showme::infotheory {

// Missing frame j between detections f1 < j < f2 (at most max_gap missing frames, i.e.
// f2 - f1 - 1 <= max_gap) gets, per coordinate, exactly p1 + (p2 - p1) * ((j - f1) / (f2 - f1))
// in double, and the slerp of the two orientations at the same fraction.
[[nodiscard]] Pose interpolate_pose(const Pose& first, Frame first_frame, const Pose& second, Frame second_frame,
                                    Frame frame);

// Streaming form: frames are pushed in order, one per frame starting at frame 0, and come out
// final, in order, as soon as they are decided — a missing frame after a detection waits until
// the next detection or until more than max_gap frames are missing (latency <= max_gap + 1).
class GapFiller {
 public:
  // Throws showme::InvalidInputError for a negative max_gap.
  explicit GapFiller(int max_gap);

  // Throws showme::InvalidInputError for a non-finite position or orientation.
  [[nodiscard]] std::vector<TrackSample> push(const std::optional<Pose>& detection);
  // End of the stream: frames after the last detection stay missing.
  [[nodiscard]] std::vector<TrackSample> finish();

  [[nodiscard]] Frame next_frame() const { return next_frame_; }

 private:
  int max_gap_;
  Frame next_frame_ = 0;
  std::optional<TrackSample> last_detection_;
  // Missing frames right after last_detection_ still waiting for their fate.
  Frame pending_missing_ = 0;
};

// Batch form over a whole track; the result has the same length as the input.
[[nodiscard]] Track fill_gaps(const Track& detections, int max_gap);

}  // namespace showme::infotheory
