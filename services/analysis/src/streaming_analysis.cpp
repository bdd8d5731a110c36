#include "showme/analysis/streaming_analysis.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "showme/core/error.hpp"

namespace showme::analysis {
namespace {

// A context this many times longer than the frames it would finalize waits for more: the work
// per frame stays bounded while a hand stays busy for minutes, at the price of a lag of up to a
// thirty-second of the busy stretch.
constexpr std::uint64_t kContextFramesPerBatch = 32;
// Robust mode estimates the jitter from the context itself: ten seconds give the median a few
// hundred second differences per element.
constexpr std::uint64_t kRobustContextFrames = 300;
// A frame this far past the last one (or past frame 0 for the first) is taken for a corrupt
// counter: every track would have to grow to it.
constexpr std::uint64_t kMaxFrameJump = 30 * 60 * 10;

bool usable(const Pose& pose) {
  const auto& q = pose.orientation;
  return pose.position.allFinite() && std::isfinite(q.x()) && std::isfinite(q.y()) && std::isfinite(q.z()) &&
         std::isfinite(q.w()) && std::abs(q.norm() - 1.0) <= kUnitQuaternionTolerance;
}

}  // namespace

StreamingAnalysis::StreamingAnalysis(SceneDescription scene, AnalysisParameters parameters, std::string demonstration)
    : scene_(std::move(scene)), parameters_(std::move(parameters)), demonstration_(std::move(demonstration)) {
  parameters_.validate();
}

std::uint64_t StreamingAnalysis::lag_frames() const noexcept {
  const auto& information = parameters_.information;
  std::uint64_t lag =
      2 * static_cast<std::uint64_t>(information.window_after()) + static_cast<std::uint64_t>(information.max_gap) + 1;
  if (parameters_.mode == DetectionMode::kRobust)
    lag += static_cast<std::uint64_t>(parameters_.robust.max_smoothing_half_width);
  return lag;
}

// What a frame's decisions look back on: the trend's values, each needing h_d, which needs d_avg
// of a whole window before; and a gap that may end just before the context starts.
std::uint64_t StreamingAnalysis::context_margin_frames() const noexcept {
  const auto& information = parameters_.information;
  std::uint64_t margin = 2 * static_cast<std::uint64_t>(information.window_before) +
                         static_cast<std::uint64_t>(information.trend_length) - 1 +
                         static_cast<std::uint64_t>(information.max_gap) + 1;
  if (parameters_.mode == DetectionMode::kRobust) {
    margin += static_cast<std::uint64_t>(parameters_.robust.max_smoothing_half_width) + kRobustContextFrames;
  }
  return margin;
}

bool StreamingAnalysis::accept_frame(const FramePoses& frame) {
  if (ended_) {
    spdlog::warn("{}: frame {} after the end of the stream is ignored", demonstration_, frame.frame);
    return false;
  }
  if (frame.end_of_stream) {
    if (!frame.elements.empty()) {
      spdlog::warn("{}: the end-of-stream sample (frame {}) carries {} poses; they are ignored", demonstration_,
                   frame.frame, frame.elements.size());
    }
    ended_ = true;
    return true;
  }
  if (last_frame_ && frame.frame <= *last_frame_) {
    spdlog::warn("{}: frame {} {} frame {}; ignored", demonstration_, frame.frame,
                 frame.frame == *last_frame_ ? "repeats" : "comes after", *last_frame_);
    return false;
  }
  const std::uint64_t previous = last_frame_.value_or(0);
  if (frame.frame - previous > kMaxFrameJump) {
    spdlog::warn("{}: frame {} is more than {} frames after frame {}; ignored", demonstration_, frame.frame,
                 kMaxFrameJump, previous);
    return false;
  }
  std::set<std::string> seen;
  for (const auto& element : frame.elements) {
    if (!scene_.is_hand(element.name) && !scene_.is_object(element.name)) {
      if (parameters_.strict_elements) {
        throw InvalidInputError(fmt::format("{}: element '{}' (frame {}) is not in the scene file", demonstration_,
                                            element.name, frame.frame));
      }
      if (ignored_elements_.insert(element.name).second) {
        spdlog::warn("{}: element '{}' is not in the scene file; its poses are ignored", demonstration_, element.name);
      }
      continue;
    }
    if (!seen.insert(element.name).second) {
      spdlog::warn("{}: frame {} has '{}' twice; the first pose counts", demonstration_, frame.frame, element.name);
      continue;
    }
    if (!usable(element.pose)) {
      spdlog::warn("{}: frame {}: the pose of '{}' is not finite or its quaternion is not unit; taken as not detected",
                   demonstration_, frame.frame, element.name);
      continue;
    }
    poses_.samples.push_back({static_cast<std::int64_t>(frame.frame), frame.time_s, element.name, element.pose, 0});
  }
  last_frame_ = frame.frame;
  return true;
}

std::vector<SceneGraph> StreamingAnalysis::add(const FramePoses& frame) {
  if (!accept_frame(frame) || ended_ || poses_.samples.empty()) return {};
  // A pose at frame j can still change (a gap being filled) until a later detection of the
  // element arrives or the gap is longer than max_gap, so only frames up to `settled` are known
  // for good; a graph needs them up to lag frames after its own (lag_frames()).
  const auto max_gap = static_cast<std::uint64_t>(parameters_.information.max_gap);
  const std::uint64_t received = *last_frame_;
  const auto detected = static_cast<std::uint64_t>(poses_.samples.back().frame);
  if (received < max_gap + 1) return {};
  const std::uint64_t settled = std::min(detected, received - max_gap - 1);
  const std::uint64_t after = lag_frames() - max_gap - 1;
  if (settled < after) return {};
  const std::uint64_t horizon = settled - after + 1;  // graphs of the frames below are final
  if (horizon <= final_frames_) return {};

  // The builder carries each hand's state from frame to frame, but forgets it at a frame where
  // the hand has no graph. So a context that starts a margin before a final frame where no hand
  // had a graph gives the same graphs from there on as the whole prefix, as long as it has no
  // graph at that frame either (checked; otherwise the whole prefix is analysed).
  const std::uint64_t margin = context_margin_frames();
  std::uint64_t start = last_idle_frame_ && *last_idle_frame_ >= margin ? *last_idle_frame_ - margin : 0;
  const std::uint64_t batch = std::max<std::uint64_t>(1, (received + 1 - start) / kContextFramesPerBatch);
  if (horizon - final_frames_ < batch) return {};
  auto graphs = graphs_of_context(start);
  if (start > 0 && std::any_of(graphs.begin(), graphs.end(),
                               [this](const SceneGraph& graph) { return graph.frame == *last_idle_frame_; })) {
    spdlog::debug("{}: the context from frame {} has a graph at idle frame {}; analysing from frame 0", demonstration_,
                  start, *last_idle_frame_);
    start = 0;
    graphs = graphs_of_context(start);
  }

  std::vector<SceneGraph> ready;
  for (auto& graph : graphs) {
    if (graph.frame >= final_frames_ && graph.frame < horizon) ready.push_back(std::move(graph));
  }
  for (std::uint64_t f = horizon; f-- > final_frames_;) {
    const bool busy =
        std::any_of(ready.begin(), ready.end(), [f](const SceneGraph& graph) { return graph.frame == f; });
    if (!busy) {
      last_idle_frame_ = f;
      break;
    }
  }
  final_frames_ = horizon;
  return ready;
}

std::vector<SceneGraph> StreamingAnalysis::graphs_of_context(std::uint64_t start) {
  PoseStream context;
  const auto first =
      std::lower_bound(poses_.samples.begin(), poses_.samples.end(), static_cast<std::int64_t>(start),
                       [](const PoseSample& sample, std::int64_t frame) { return sample.frame < frame; });
  for (auto sample = first; sample != poses_.samples.end(); ++sample) {
    context.samples.push_back(*sample);
    context.samples.back().frame -= static_cast<std::int64_t>(start);
  }
  if (context.samples.empty()) return {};
  ++context_analyses_;
  context_frames_analysed_ += static_cast<std::uint64_t>(context.frame_count());
  auto graphs = detect_interactions(context, demonstration_, scene_, parameters_).scene_graphs;
  for (auto& graph : graphs) {
    graph.frame += start;
    graph.time_s = static_cast<double>(graph.frame) / parameters_.scene_graph.frame_rate_hz;
    graph.demonstration = demonstration_;
  }
  return graphs;
}

AnalysisResult StreamingAnalysis::finish() const {
  if (poses_.samples.empty()) {
    throw InvalidInputError(fmt::format("{}: no pose of a scene element arrived: nothing to analyse", demonstration_));
  }
  AnalysisResult result = analyze_demonstration(poses_, demonstration_, scene_, parameters_);
  result.ignored_elements.assign(ignored_elements_.begin(), ignored_elements_.end());
  for (auto& graph : result.scene_graphs) graph.demonstration = demonstration_;
  result.segmentation.demonstration = demonstration_;
  result.task_plan.demonstration = demonstration_;
  return result;
}

}  // namespace showme::analysis
