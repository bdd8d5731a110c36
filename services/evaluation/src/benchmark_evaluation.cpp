#include "showme/evaluation/benchmark_evaluation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <numeric>
#include <string>
#include <thread>

#include "showme/core/error.hpp"
#include "showme/dataset/demonstration_generator.hpp"
#include "showme/dataset/task_catalog.hpp"
#include "showme/evaluation/perceived_demonstration.hpp"

namespace showme::evaluation {
namespace {

dataset::DemonstrationSpec at_level(dataset::DemonstrationSpec spec, double noise_sigma_m, double dropout_rate) {
  spec.noise_sigma_m = noise_sigma_m;
  spec.dropout_rate = dropout_rate;
  return spec;
}

// fn(i) for i = 0 ... count-1 on `threads` threads; fn must not throw.
template <class Function>
void for_each_index(std::size_t count, int threads, Function&& fn) {
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (auto i = next++; i < count; i = next++) fn(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads && static_cast<std::size_t>(t) < count; ++t) pool.emplace_back(work);
  work();
  for (auto& thread : pool) thread.join();
}

int task_order(dataset::Task task) {
  const auto& tasks = dataset::all_tasks();
  const auto found =
      std::find_if(tasks.begin(), tasks.end(), [task](const dataset::TaskInfo& info) { return info.task == task; });
  return static_cast<int>(found - tasks.begin());
}

}  // namespace

DemonstrationLabels labels_of(const dataset::DemonstrationSpec& spec) {
  const auto& info = dataset::task_info(spec.task);
  return {dataset::demonstration_id(spec), fmt::format("{} {}", info.number, info.name),
          std::string(dataset::context_name(info.context)), task_order(spec.task), info.number};
}

DemonstrationInput input_of(const dataset::DemonstrationSpec& spec) {
  auto demonstration = dataset::generate_demonstration(spec);
  DemonstrationInput input;
  input.labels = labels_of(spec);
  input.labels.id = demonstration.id;
  input.scene = std::move(demonstration.scene);
  input.ground_truth = std::move(demonstration.ground_truth);
  input.poses = std::move(demonstration.poses);
  for (const auto& pass : demonstration.pass_bys) {
    input.pass_bys.push_back({pass.carried, pass.passed, pass.speed_mps, pass.closest_distance_m});
  }
  if (spec.noise_sigma_m != 0.0 || spec.dropout_rate != 0.0) {
    input.reference_poses = dataset::generate_demonstration(at_level(spec, 0.0, 0.0)).poses;
  }
  return input;
}

DemonstrationInput perceived_input_of(const dataset::DemonstrationSpec& spec,
                                      const std::filesystem::path& work_directory) {
  auto demonstration = dataset::generate_demonstration(at_level(spec, 0.0, 0.0));
  DemonstrationInput input;
  input.labels = labels_of(spec);
  input.labels.id = demonstration.id;
  input.poses = perceive_rendered_demonstration(demonstration, work_directory / demonstration.id);
  input.scene = std::move(demonstration.scene);
  input.ground_truth = std::move(demonstration.ground_truth);
  input.reference_poses = std::move(demonstration.poses);
  for (const auto& pass : demonstration.pass_bys) {
    input.pass_bys.push_back({pass.carried, pass.passed, pass.speed_mps, pass.closest_distance_m});
  }
  return input;
}

EvaluationReport evaluate_benchmark(const dataset::BenchmarkDefinition& definition, const BenchmarkOptions& options,
                                    const BenchmarkProgress& progress) {
  EvaluationReport report;
  report.benchmark = definition.name;
  if (options.settings.run_showme) report.methods.push_back(Method::kShowme);
  if (options.settings.run_velocity) report.methods.push_back(Method::kVelocity);
  const auto& specs = definition.demonstrations;
  if (options.through_video) {
    auto outcomes = evaluate_demonstrations(
        specs.size(), [&](std::size_t i) { return perceived_input_of(specs[i], *options.through_video); },
        [&](std::size_t i) { return labels_of(specs[i]); }, options.settings, options.threads,
        [&](std::size_t finished) {
          if (progress) progress(0, finished, specs.size());
        });
    report.levels.push_back(summarize(0.0, 0.0, std::move(outcomes)));
    report.levels.back().through_video = true;
    return report;
  }
  for (std::size_t level = 0; level < options.noise_levels_m.size(); ++level) {
    const double noise = options.noise_levels_m[level];
    auto outcomes = evaluate_demonstrations(
        specs.size(), [&](std::size_t i) { return input_of(at_level(specs[i], noise, options.dropout_rate)); },
        [&](std::size_t i) { return labels_of(specs[i]); }, options.settings, options.threads,
        [&](std::size_t finished) {
          if (progress) progress(level, finished, specs.size());
        });
    report.levels.push_back(summarize(noise, options.dropout_rate, std::move(outcomes)));
  }
  return report;
}

std::vector<VelocityTuningPoint> tune_velocity_parameters(
    const dataset::BenchmarkDefinition& definition, const std::vector<double>& noise_levels_m, double dropout_rate,
    const VelocityTuningGrid& grid, int threads, const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto& specs = definition.demonstrations;
  std::vector<std::vector<DemonstrationInput>> inputs;
  for (const double noise : noise_levels_m) {
    std::vector<DemonstrationInput> level(specs.size());
    // Generated once for the whole grid. A spec the generator refuses is a bug of the tuning
    // file, not a data point: let it throw, after the threads are done.
    std::vector<std::string> errors(specs.size());
    for_each_index(specs.size(), threads, [&](std::size_t i) {
      try {
        level[i] = input_of(at_level(specs[i], noise, dropout_rate));
      } catch (const std::exception& error) {
        errors[i] = error.what();
      }
    });
    for (const auto& error : errors) {
      if (!error.empty()) throw Error(fmt::format("tuning benchmark {}: {}", definition.name, error));
    }
    inputs.push_back(std::move(level));
  }
  std::vector<VelocityParameters> points;
  for (const auto window : grid.smoothing_half_windows) {
    for (const auto moving : grid.moving_speeds) {
      for (const auto relative : grid.relative_speeds) {
        for (const auto tolerance : grid.complexity_tolerances) {
          VelocityParameters parameters;
          parameters.smoothing_half_window = window;
          parameters.moving_speed = moving;
          parameters.still_speed = moving;
          parameters.relative_speed = relative;
          parameters.complexity_tolerance = tolerance;
          points.push_back(parameters);
        }
      }
    }
  }
  std::vector<VelocityTuningPoint> results;
  for (std::size_t p = 0; p < points.size(); ++p) {
    EvaluationSettings settings;
    settings.run_showme = false;
    settings.velocity = points[p];
    VelocityTuningPoint result{points[p], {}, 0.0, 0};
    for (const auto& level : inputs) {
      std::vector<char> succeeded(level.size(), 0);
      for_each_index(level.size(), threads, [&](std::size_t i) {
        const auto outcome = evaluate_demonstration(level[i], settings);
        succeeded[i] = outcome.velocity && outcome.velocity->comparison.success ? 1 : 0;
      });
      const auto successes = std::count(succeeded.begin(), succeeded.end(), 1);
      result.successes += static_cast<std::size_t>(successes);
      result.success_rates.push_back(
          level.empty() ? 0.0 : static_cast<double>(successes) / static_cast<double>(level.size()));
    }
    result.mean_success_rate = result.success_rates.empty()
                                   ? 0.0
                                   : std::accumulate(result.success_rates.begin(), result.success_rates.end(), 0.0) /
                                         static_cast<double>(result.success_rates.size());
    results.push_back(std::move(result));
    if (progress) progress(p + 1, points.size());
  }
  std::stable_sort(results.begin(), results.end(), [](const VelocityTuningPoint& a, const VelocityTuningPoint& b) {
    return a.successes > b.successes;
  });
  return results;
}

}  // namespace showme::evaluation
