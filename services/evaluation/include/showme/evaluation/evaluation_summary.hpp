// The figures of an evaluation: per task, per context and overall, each method's success rate,
// its activity boundary errors (median and 95th percentile) and its confusion table of
// interaction classes, at one noise level.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "showme/evaluation/demonstration_evaluation.hpp"
#include "showme/evaluation/interaction_confusion.hpp"

namespace showme::evaluation {

struct MethodSummary {
  std::size_t demonstrations{0};
  std::size_t successes{0};
  // Every boundary error (frames) of every matched activity, successes and failures alike: an
  // activity found with the right primitives can still start or end late.
  std::vector<std::uint64_t> boundary_errors_frames;
  ConfusionTable confusion;

  void add(const MethodOutcome& outcome);
  [[nodiscard]] double success_rate() const;                          // 0 ... 1; 0 without demonstrations
  [[nodiscard]] std::optional<double> boundary_error_median() const;  // frames
  [[nodiscard]] std::optional<double> boundary_error_p95() const;     // frames
};

struct GroupSummary {
  std::string name;
  MethodSummary showme;
  MethodSummary velocity;
  [[nodiscard]] const MethodSummary& of(Method method) const { return method == Method::kShowme ? showme : velocity; }
};

// The pass-bys whose carrying speed lies in [low_mps, high_mps), and per method how many left the
// passed object out of the primitives and how many of their demonstrations were right overall.
struct PassByBand {
  double low_mps{0.0};
  double high_mps{0.0};
  struct Counts {
    std::size_t passed_object_absent{0};
    std::size_t demonstration_successes{0};
  };
  std::size_t pass_bys{0};
  Counts showme;
  Counts velocity;
  [[nodiscard]] const Counts& of(Method method) const { return method == Method::kShowme ? showme : velocity; }
};

inline constexpr double kPassByBandWidthMps = 0.1;

struct NoiseLevelSummary {
  double noise_sigma_m{0.0};
  double dropout_rate{0.0};
  bool through_video{false};           // poses perceived from rendered videos, not generated with noise
  std::vector<GroupSummary> tasks;     // in task order
  std::vector<GroupSummary> contexts;  // in order of first appearance
  std::vector<GroupSummary> extra;     // named subsets, e.g. the paper's tasks 3-5
  GroupSummary overall;
  std::vector<PassByBand> pass_by_bands;             // bands kPassByBandWidthMps wide, only those with pass-bys
  std::vector<DemonstrationOutcome> demonstrations;  // in benchmark order
};

[[nodiscard]] NoiseLevelSummary summarize(double noise_sigma_m, double dropout_rate,
                                          std::vector<DemonstrationOutcome> demonstrations);

}  // namespace showme::evaluation
