#include "showme/analysis/demonstration_analysis.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <map>
#include <set>

#include "showme/bt/activity_tree.hpp"
#include "showme/bt/behavior_tree_xml.hpp"
#include "showme/core/error.hpp"
#include "showme/infotheory/gap_filler.hpp"
#include "showme/scene/interaction_signals.hpp"
#include "showme/scene/scene_graph_builder.hpp"
#include "showme/segmentation/task_segmenter.hpp"

namespace showme::analysis {
namespace {

std::vector<infotheory::NamedTrack> tracks_of(const std::vector<std::string>& names,
                                              const std::map<std::string, infotheory::Track>& detections, int max_gap) {
  std::vector<infotheory::NamedTrack> tracks;
  for (const auto& name : names) tracks.push_back({name, infotheory::fill_gaps(detections.at(name), max_gap)});
  return tracks;
}

}  // namespace

AnalysisResult detect_interactions(const PoseStream& poses, const std::string& source_name,
                                   const SceneDescription& scene, const AnalysisParameters& parameters,
                                   const ProgressCallback& progress) {
  const auto report = [&progress](std::string_view stage) {
    if (progress) progress(stage);
  };
  parameters.validate();
  AnalysisResult result;
  result.scene = scene;
  result.parameters = parameters;

  const auto frames = static_cast<std::size_t>(poses.frame_count());
  std::map<std::string, infotheory::Track> detections;
  for (const auto& hand : scene.hands) detections[hand].resize(frames);
  for (const auto& object : scene.objects) detections[object.name].resize(frames);
  std::set<std::string> ignored;
  for (const auto& sample : poses.samples) {
    const auto track = detections.find(sample.element);
    if (track == detections.end()) {
      if (ignored.insert(sample.element).second) {
        if (parameters.strict_elements) {
          throw InvalidInputError(fmt::format("{}:{}: element '{}' (frame {}) is not in the scene file", source_name,
                                              sample.source_line, sample.element, sample.frame));
        }
        spdlog::warn("{}: element '{}' is not in the scene file; its rows are ignored", source_name, sample.element);
      }
      continue;
    }
    track->second[static_cast<std::size_t>(sample.frame)] =
        infotheory::Pose{sample.pose.position, sample.pose.orientation};
  }
  result.ignored_elements.assign(ignored.begin(), ignored.end());

  report("measures");
  auto hand_tracks = tracks_of(scene.hands, detections, parameters.information.max_gap);
  auto object_tracks = tracks_of(scene.object_names(), detections, parameters.information.max_gap);
  const scene::InteractionSignals signals(hand_tracks, object_tracks, parameters.information);
  result.signals = signals.rows();

  // The decisions look at the paper's signals (paper mode) or at signals of tracks adapted to
  // their jitter (robust mode); signals.csv is the paper's either way.
  std::optional<scene::InteractionSignals> adapted;
  auto segmentation_parameters = parameters.segmentation;
  auto scene_graph_parameters = parameters.scene_graph;
  scene::ObjectSizes object_sizes;
  for (const auto& object : scene.objects) object_sizes.push_back(object.size);
  if (parameters.mode == DetectionMode::kRobust) {
    // The decisions see the tracks without the sightings of half-covered markers at the edges of
    // gaps, then with gaps up to max_gap filled; what is left and a hand explains is bridged.
    auto trusted = detections;
    std::size_t suspect_edges = 0;
    for (auto& [name, track] : trusted) suspect_edges += drop_suspect_gap_edges(track, estimate_jitter(track));
    spdlog::debug("{}: {} sightings at the edges of gaps dropped as half covered", source_name, suspect_edges);
    hand_tracks = tracks_of(scene.hands, trusted, parameters.information.max_gap);
    object_tracks = tracks_of(scene.object_names(), trusted, parameters.information.max_gap);
    result.occlusion_bridges = bridge_hand_occlusions(
        object_tracks, hand_tracks, scene_graph_parameters.hand_object_distance, parameters.robust.minimum_motion_m,
        parameters.information.max_gap + 1, scene_graph_parameters.frame_rate_hz);
    // A hand that loses its marker for a moment (turned over the object it grasps, blurred in a
    // fast reach) still holds what it held: up to kHandGapFrames are interpolated for the
    // decisions too, or one activity falls apart into two.
    for (auto& hand : hand_tracks) hand.track = infotheory::fill_gaps(hand.track, kHandGapFrames);
    for (const auto& bridge : result.occlusion_bridges) {
      spdlog::debug("{}: {} hidden in frames {}-{}, {}", source_name, bridge.object, bridge.first_frame,
                    bridge.last_frame, bridge.hand.empty() ? std::string("still") : "carried by " + bridge.hand);
    }
    std::vector<double> jitters;
    for (const auto* tracks : {&hand_tracks, &object_tracks}) {
      for (const auto& track : *tracks) jitters.push_back(estimate_jitter(track.track));
    }
    const auto adaptation = adapt_to_noise(jitters, parameters.information.quantum, parameters.robust);
    for (auto* tracks : {&hand_tracks, &object_tracks}) {
      for (auto& track : *tracks) track.track = smooth_track(track.track, adaptation.smoothing_half_width);
    }
    auto information = parameters.information;
    information.quantum = adaptation.quantum_m;
    information.estimator = infotheory::EntropyEstimator::kMillerMadow;
    adapted.emplace(std::move(hand_tracks), std::move(object_tracks), information);
    scene_graph_parameters.prefer_object_under_hand = true;
    scene_graph_parameters.minimum_motion_m = parameters.robust.minimum_motion_m + 4.0 * adaptation.residual_jitter_m;
    segmentation_parameters.require_settling = true;
    segmentation_parameters.complexity_over_manipulation_only = true;
    segmentation_parameters.settle_speed_m_s = parameters.robust.settle_speed_m_s;
    segmentation_parameters.speed_span_frames = adaptation.speed_span_frames;
    segmentation_parameters.minimum_unit_frames = parameters.robust.minimum_unit_frames;
    result.noise_adaptation = adaptation;
  }
  const scene::InteractionSignals& deciding = adapted ? *adapted : signals;

  report("scene graphs");
  std::vector<segmentation::HandGraphs> hands;
  for (std::size_t hand = 0; hand < scene.hands.size(); ++hand) {
    hands.push_back(
        {scene.hands[hand], scene::build_scene_graphs(deciding, hand, scene_graph_parameters, object_sizes)});
  }
  for (std::size_t frame = 0; frame < frames; ++frame) {
    for (const auto& hand : hands) {
      if (hand.graphs[frame]) result.scene_graphs.push_back(*hand.graphs[frame]);
    }
  }
  report("segmentation");
  result.segmentation = segmentation::segment_demonstration(
      hands,
      [&deciding](const std::string& element, std::uint64_t frame) {
        return deciding.pose_of(element, static_cast<infotheory::Frame>(frame));
      },
      segmentation_parameters);
  result.segmentation.frames = frames;
  return result;
}

AnalysisResult analyze_demonstration(const PoseStream& poses, const std::string& source_name,
                                     const SceneDescription& scene, const AnalysisParameters& parameters,
                                     const ProgressCallback& progress) {
  AnalysisResult result = detect_interactions(poses, source_name, scene, parameters, progress);
  if (result.segmentation.activities.empty()) {
    throw InvalidInputError(
        fmt::format("{}: no hand manipulates any object of the scene in {} frames: nothing to program", source_name,
                    result.segmentation.frames));
  }
  if (progress) progress("behavior tree");
  result.task_plan = task_plan_of(result.segmentation);
  return result;
}

TaskPlan task_plan_of(const Segmentation& segmentation) {
  TaskPlan plan;
  plan.demonstration = segmentation.demonstration;
  for (const auto& activity : segmentation.activities) {
    plan.activities.push_back({activity.hand, activity.object, activity.primitives});
  }
  plan.behavior_tree_xml = bt::to_xml(bt::build_behavior_tree(plan.activities));
  return plan;
}

}  // namespace showme::analysis
