// `showme eval`'s run: every demonstration of a benchmark definition generated in memory at each
// noise level, segmented by showme and by the velocity baseline, and compared with its ground
// truth; and the one-off grid search that tuned the baseline's thresholds on the tuning set.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

#include "showme/dataset/benchmark_definition.hpp"
#include "showme/evaluation/demonstration_evaluation.hpp"
#include "showme/evaluation/evaluation_report.hpp"
#include "showme/evaluation/velocity_segmenter.hpp"

namespace showme::evaluation {

struct BenchmarkOptions {
  // Each level replaces every entry's own noise and dropout rate: the same demonstrations are
  // seen through a worse camera, level by level.
  std::vector<double> noise_levels_m{0.0, 0.01, 0.03, 0.05};
  double dropout_rate{0.0};
  EvaluationSettings settings;
  int threads{2};
  // Instead of the noise levels: each demonstration rendered to video and perceived (see
  // perceived_demonstration.hpp), in a scratch directory per demonstration under this one.
  std::optional<std::filesystem::path> through_video;
};

// Called after each demonstration: level index, demonstrations finished in it, demonstrations per level.
using BenchmarkProgress = std::function<void(std::size_t level, std::size_t finished, std::size_t total)>;

[[nodiscard]] DemonstrationLabels labels_of(const dataset::DemonstrationSpec& spec);
// The demonstration as both methods see it, with its noise-free poses for the confusion table.
[[nodiscard]] DemonstrationInput input_of(const dataset::DemonstrationSpec& spec);
// The noise-free demonstration with the poses perception recovers from its rendered video.
[[nodiscard]] DemonstrationInput perceived_input_of(const dataset::DemonstrationSpec& spec,
                                                    const std::filesystem::path& work_directory);

[[nodiscard]] EvaluationReport evaluate_benchmark(const dataset::BenchmarkDefinition& definition,
                                                  const BenchmarkOptions& options,
                                                  const BenchmarkProgress& progress = {});

// The grid the baseline was tuned over; every combination is tried (still_speed = moving_speed).
struct VelocityTuningGrid {
  std::vector<int> smoothing_half_windows{3, 5, 8, 12, 16};
  std::vector<double> moving_speeds{0.05, 0.08, 0.12, 0.18, 0.25, 0.35};
  std::vector<double> relative_speeds{0.05, 0.10, 0.15, 0.25, 0.40};
  std::vector<double> complexity_tolerances{0.02, 0.05, 0.10, 0.20};
};

struct VelocityTuningPoint {
  VelocityParameters parameters;
  std::vector<double> success_rates;  // per noise level
  double mean_success_rate{0.0};
  std::size_t successes{0};  // over all levels: what the points are ranked by
};

// Every grid point, best first (most successes over all levels; ties keep grid order). The inputs
// are generated once and kept in memory.
[[nodiscard]] std::vector<VelocityTuningPoint> tune_velocity_parameters(
    const dataset::BenchmarkDefinition& definition, const std::vector<double>& noise_levels_m, double dropout_rate,
    const VelocityTuningGrid& grid, int threads,
    const std::function<void(std::size_t done, std::size_t total)>& progress = {});

}  // namespace showme::evaluation
