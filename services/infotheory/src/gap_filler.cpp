#include "showme/infotheory/gap_filler.hpp"

#include <string>

#include "showme/core/error.hpp"

namespace showme::infotheory {

namespace {

void require_finite(const Pose& pose, Frame frame) {
  if (!pose.position.allFinite() || !pose.orientation.coeffs().allFinite()) {
    throw InvalidInputError("gap filling: non-finite pose at frame " + std::to_string(frame));
  }
}

}  // namespace

Pose interpolate_pose(const Pose& first, Frame first_frame, const Pose& second, Frame second_frame, Frame frame) {
  // The fraction first (docs/algorithm.md, "Pose tracks and gaps"): p1 + (p2 - p1) * t differs in the last bit from
  // p1 * (1 - t) + p2 * t, and floor(v / q) can turn that bit into a different bin.
  const double fraction = static_cast<double>(frame - first_frame) / static_cast<double>(second_frame - first_frame);
  Pose pose;
  for (Eigen::Index axis = 0; axis < 3; ++axis) {
    const double p1 = first.position[axis];
    const double p2 = second.position[axis];
    pose.position[axis] = p1 + (p2 - p1) * fraction;
  }
  pose.orientation = first.orientation.slerp(fraction, second.orientation);
  return pose;
}

GapFiller::GapFiller(int max_gap) : max_gap_(max_gap) {
  if (max_gap < 0) {
    throw InvalidInputError("gap filling: max_gap must not be negative, got " + std::to_string(max_gap));
  }
}

std::vector<TrackSample> GapFiller::push(const std::optional<Pose>& detection) {
  const Frame frame = next_frame_++;
  std::vector<TrackSample> decided;
  if (!detection) {
    if (!last_detection_) {
      decided.push_back(TrackSample{frame, std::nullopt});  // before the first detection
      return decided;
    }
    ++pending_missing_;
    if (pending_missing_ == max_gap_ + 1) {
      // The gap is now too long whatever comes next: its frames stay missing.
      for (Frame missing = frame - max_gap_; missing <= frame; ++missing) {
        decided.push_back(TrackSample{missing, std::nullopt});
      }
    } else if (pending_missing_ > max_gap_ + 1) {
      decided.push_back(TrackSample{frame, std::nullopt});
    }
    return decided;
  }

  require_finite(*detection, frame);
  if (last_detection_ && pending_missing_ > 0 && pending_missing_ <= max_gap_) {
    const Frame first_frame = last_detection_->frame;
    for (Frame missing = first_frame + 1; missing < frame; ++missing) {
      decided.push_back(
          TrackSample{missing, interpolate_pose(*last_detection_->pose, first_frame, *detection, frame, missing)});
    }
  }
  decided.push_back(TrackSample{frame, detection});
  last_detection_ = TrackSample{frame, detection};
  pending_missing_ = 0;
  return decided;
}

std::vector<TrackSample> GapFiller::finish() {
  std::vector<TrackSample> decided;
  if (pending_missing_ > 0 && pending_missing_ <= max_gap_) {
    // Nothing is extrapolated past the last detection.
    for (Frame missing = next_frame_ - pending_missing_; missing < next_frame_; ++missing) {
      decided.push_back(TrackSample{missing, std::nullopt});
    }
  }
  pending_missing_ = 0;
  last_detection_.reset();
  return decided;
}

Track fill_gaps(const Track& detections, int max_gap) {
  GapFiller filler(max_gap);
  Track filled(detections.size());
  const auto store = [&filled](const std::vector<TrackSample>& samples) {
    for (const TrackSample& sample : samples) {
      filled[static_cast<std::size_t>(sample.frame)] = sample.pose;
    }
  };
  for (const std::optional<Pose>& detection : detections) {
    store(filler.push(detection));
  }
  store(filler.finish());
  return filled;
}

}  // namespace showme::infotheory
