// One demonstration judged by both methods (showme's analysis, the velocity baseline) against its
// ground truth; many of them judged on several threads, results kept in input order so that a
// run's output never depends on scheduling.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "showme/analysis/analysis_parameters.hpp"
#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/core/segmentation.hpp"
#include "showme/evaluation/interaction_confusion.hpp"
#include "showme/evaluation/segmentation_comparison.hpp"
#include "showme/evaluation/velocity_segmenter.hpp"

namespace showme::evaluation {

enum class Method { kShowme, kVelocity };
[[nodiscard]] const char* to_string(Method method);

// What a demonstration is grouped by in the summaries.
struct DemonstrationLabels {
  std::string id;
  std::string task;     // e.g. "3 toast"
  std::string context;  // e.g. "kitchen"
  int task_order{0};    // rows of the task table come in this order
  int task_number{0};   // the paper's task number, 1-5
};

// A background object the carried object passed within d_oo of without interacting with it: the
// robot must not be sent to it, so it must not appear in any primitive.
struct PassByCase {
  std::string carried;
  std::string passed;
  double speed_mps{0.0};           // of the carried object at the closest approach
  double closest_distance_m{0.0};  // in the table plane, centre to centre
};

struct DemonstrationInput {
  DemonstrationLabels labels;
  PoseStream poses;
  SceneDescription scene;
  Segmentation ground_truth;
  // The noise-free poses of the same demonstration, which place the HOO frames of a ground truth
  // without units (interaction_confusion.hpp) within d_oo of the scene-graph parameters; absent:
  // `poses` serve.
  std::optional<PoseStream> reference_poses;
  std::vector<PassByCase> pass_bys;
};

struct EvaluationSettings {
  analysis::AnalysisParameters analysis;
  VelocityParameters velocity;
  bool run_showme{true};
  bool run_velocity{true};
};

struct MethodOutcome {
  Comparison comparison;  // a method that throws fails with "analysis failed: <message>"
  ConfusionTable confusion;
  // One per DemonstrationOutcome::pass_bys, in that order: true when the passed object is named
  // by none of the method's primitives.
  std::vector<bool> passed_object_absent;
};

struct DemonstrationOutcome {
  DemonstrationLabels labels;
  std::optional<MethodOutcome> showme;  // absent when the method was not run
  std::optional<MethodOutcome> velocity;
  std::vector<PassByCase> pass_bys;
  [[nodiscard]] const std::optional<MethodOutcome>& of(Method method) const {
    return method == Method::kShowme ? showme : velocity;
  }
};

// Never throws for a demonstration the analysis rejects: that is a failure of the method.
[[nodiscard]] DemonstrationOutcome evaluate_demonstration(const DemonstrationInput& input,
                                                          const EvaluationSettings& settings);

// Builds input i (called on a worker thread; it may throw, which fails both methods of i with
// the message) and evaluates it, for i = 0 ... count-1, on `threads` threads. Results are in
// index order. `done` (optional) is called under a lock after each demonstration, for progress.
using InputFactory = std::function<DemonstrationInput(std::size_t index)>;
using LabelsOf = std::function<DemonstrationLabels(std::size_t index)>;
[[nodiscard]] std::vector<DemonstrationOutcome> evaluate_demonstrations(
    std::size_t count, const InputFactory& make_input, const LabelsOf& labels_of, const EvaluationSettings& settings,
    int threads, const std::function<void(std::size_t finished)>& done = {});

}  // namespace showme::evaluation
