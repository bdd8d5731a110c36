#include "showme/analysis/noise_adaptation.hpp"

#include <algorithm>
#include <cmath>

namespace showme::analysis {

double estimate_jitter(const infotheory::Track& track) {
  std::vector<double> second_differences;
  for (std::size_t i = 1; i + 1 < track.size(); ++i) {
    if (!track[i - 1] || !track[i] || !track[i + 1]) continue;
    const Eigen::Vector3d second = track[i + 1]->position - 2.0 * track[i]->position + track[i - 1]->position;
    second_differences.push_back(std::abs(second.x()));
    second_differences.push_back(std::abs(second.y()));
  }
  if (second_differences.empty()) return 0.0;
  const auto middle = second_differences.begin() + static_cast<std::ptrdiff_t>(second_differences.size() / 2);
  std::nth_element(second_differences.begin(), middle, second_differences.end());
  // The median of |N(0, 6 s^2)| is 0.6745 * sqrt(6) s.
  constexpr double kMedianToDeviation = 1.0 / (0.67448975 * 2.44948974);
  return *middle * kMedianToDeviation;
}

infotheory::Track smooth_track(const infotheory::Track& track, int half_width) {
  if (half_width <= 0) return track;
  infotheory::Track smoothed = track;
  const auto length = static_cast<std::ptrdiff_t>(track.size());
  for (std::ptrdiff_t i = 0; i < length; ++i) {
    if (!track[static_cast<std::size_t>(i)]) continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (std::ptrdiff_t j = std::max<std::ptrdiff_t>(0, i - half_width); j <= std::min(length - 1, i + half_width);
         ++j) {
      if (!track[static_cast<std::size_t>(j)]) continue;
      sum += track[static_cast<std::size_t>(j)]->position;
      ++count;
    }
    smoothed[static_cast<std::size_t>(i)]->position = sum / count;
  }
  return smoothed;
}

NoiseAdaptation adapt_to_noise(const std::vector<double>& jitters, double quantum, const RobustParameters& parameters) {
  NoiseAdaptation adaptation;
  adaptation.jitter_m = jitters.empty() ? 0.0 : *std::max_element(jitters.begin(), jitters.end());
  // A moving average of m frames divides the jitter by sqrt(m); aim at an eighth of a bin (chosen
  // on the tuning set among a third, a sixth, an eighth and a tenth).
  const double wanted = std::pow(8.0 * adaptation.jitter_m / quantum, 2.0);
  const int frames = static_cast<int>(std::ceil(wanted));
  adaptation.smoothing_half_width = std::clamp((frames - 1 + 1) / 2, 0, parameters.max_smoothing_half_width);
  adaptation.residual_jitter_m = adaptation.jitter_m / std::sqrt(2.0 * adaptation.smoothing_half_width + 1.0);
  adaptation.quantum_m = std::max(quantum, parameters.quantum_per_jitter * adaptation.residual_jitter_m);
  // The settling speed is a difference of two smoothed positions: span it so that the residual
  // jitter adds well under the settling threshold.
  const double span_seconds = 3.0 * adaptation.residual_jitter_m / std::max(parameters.settle_speed_m_s, 1e-6);
  adaptation.speed_span_frames = std::clamp(static_cast<int>(std::ceil(span_seconds * 30.0 / 2.0)), 5, 20);
  return adaptation;
}

}  // namespace showme::analysis
