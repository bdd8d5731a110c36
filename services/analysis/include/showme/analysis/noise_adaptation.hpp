// The robust mode's answer to tracking jitter: estimate each element's jitter from its track,
// smooth the tracks just enough, and widen the bins to what is left, so that the decisions of
// docs/algorithm.md, "Scene graphs", see motion rather than noise. signals.csv keeps the paper's
// measures regardless.
#pragma once

#include <vector>

#include "showme/infotheory/information_parameters.hpp"
#include "showme/infotheory/signal_computer.hpp"
#include "showme/infotheory/track.hpp"

namespace showme::analysis {

struct RobustParameters {
  // Bins at least this many times the jitter left after smoothing.
  double quantum_per_jitter{2.5};
  // The widest centred moving average, in frames either side (25: 0.83 s at 30 Hz; chosen on
  // examples/benchmark/tuning.yaml among 7, 12, 18, 25, 35).
  int max_smoothing_half_width{25};
  // An HOO unit counts only if the held object slows below this somewhere in it (m/s).
  double settle_speed_m_s{0.05};
  // Units shorter than this between idle periods are flickers (frames).
  int minimum_unit_frames{10};
  // An object is manipulated only if it moves more than this plus 4 residual jitters over the
  // window (metres).
  double minimum_motion_m{0.01};
};

// What the robust mode estimated and chose, written into segmentation.json.
struct NoiseAdaptation {
  double jitter_m{0.0};           // largest per-element jitter estimate (standard deviation)
  int smoothing_half_width{0};    // frames either side of the moving average
  double residual_jitter_m{0.0};  // after smoothing
  double quantum_m{0.0};          // bin width of the decisions
  int speed_span_frames{0};       // frames either side for the settling speed
};

// Jitter (standard deviation, metres) of a track from the median absolute second difference of
// its coordinates: smooth motion adds almost nothing to a second difference at 30 Hz, white
// noise of deviation s gives a deviation of s * sqrt(6).
[[nodiscard]] double estimate_jitter(const infotheory::Track& track);

// Centred moving average of the positions over +-half_width frames (fewer at the ends and next
// to missing frames); orientations are kept.
[[nodiscard]] infotheory::Track smooth_track(const infotheory::Track& track, int half_width);

// Chooses smoothing and bin width for tracks with the given jitter estimates.
[[nodiscard]] NoiseAdaptation adapt_to_noise(const std::vector<double>& jitters, double quantum,
                                             const RobustParameters& parameters);

}  // namespace showme::analysis
