// The whole analysis of one demonstration in one call: pose stream and scene in, the
// signals, the scene graph of every frame, the segmentation and the Behavior Tree out.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "showme/analysis/analysis_parameters.hpp"
#include "showme/analysis/noise_adaptation.hpp"
#include "showme/analysis/occlusion_bridging.hpp"
#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/core/scene_graph.hpp"
#include "showme/core/segmentation.hpp"
#include "showme/core/task_plan.hpp"
#include "showme/infotheory/signal_computer.hpp"

namespace showme::analysis {

struct AnalysisResult {
  SceneDescription scene;
  AnalysisParameters parameters;
  std::vector<std::string> ignored_elements;        // in the pose stream, not in the scene
  std::vector<infotheory::SignalRow> signals;       // signals.csv: the paper's measures, whatever the mode
  std::optional<NoiseAdaptation> noise_adaptation;  // robust mode: what it estimated and chose
  std::vector<OcclusionBridge> occlusion_bridges;   // robust mode: held objects hidden by the hand
  std::vector<SceneGraph> scene_graphs;             // frames with a graph, by frame then hand
  Segmentation segmentation;
  TaskPlan task_plan;
};

// Called as each stage of the analysis starts ("measures", "scene graphs", "segmentation",
// "behavior tree"), for a progress line on long demonstrations.
using ProgressCallback = std::function<void(std::string_view stage)>;

// Everything but the task plan: signals, scene graphs and segmentation (which may hold no
// activity). Throws InvalidInputError for bad input.
[[nodiscard]] AnalysisResult detect_interactions(const PoseStream& poses, const std::string& source_name,
                                                 const SceneDescription& scene, const AnalysisParameters& parameters,
                                                 const ProgressCallback& progress = {});

// `source_name` names the pose stream in messages. Throws InvalidInputError for bad input, and
// for a demonstration in which no hand manipulates anything (there is nothing to program).
[[nodiscard]] AnalysisResult analyze_demonstration(const PoseStream& poses, const std::string& source_name,
                                                   const SceneDescription& scene, const AnalysisParameters& parameters,
                                                   const ProgressCallback& progress = {});

// The task plan of a segmentation: one activity plan per activity and their Behavior Tree, as
// analyze_demonstration builds it (also for a segmentation read back from segmentation.json).
[[nodiscard]] TaskPlan task_plan_of(const Segmentation& segmentation);

}  // namespace showme::analysis
