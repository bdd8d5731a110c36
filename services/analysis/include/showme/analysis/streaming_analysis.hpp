// One demonstration analysed while its frames arrive: each frame's scene graphs as soon as they
// can no longer change, and at the end the whole analysis, the same as analyze_demonstration on
// the whole stream. No DDS here: the analysis service feeds it from its subscription.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "showme/analysis/analysis_parameters.hpp"
#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/core/element_poses.hpp"
#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/core/scene_graph.hpp"

namespace showme::analysis {

class StreamingAnalysis {
 public:
  // Throws InvalidInputError for unusable parameters.
  StreamingAnalysis(SceneDescription scene, AnalysisParameters parameters, std::string demonstration);

  // Takes one frame (frames in increasing order, one sample each, the last with end_of_stream)
  // and returns the scene graphs that became final with it, by frame then hand. A repeated or
  // out-of-order frame, one after the end of the stream, an element twice in a frame or a pose
  // that is not finite with a unit quaternion is ignored with a warning; an element not in the
  // scene is ignored with one warning (an InvalidInputError with strict_elements).
  [[nodiscard]] std::vector<SceneGraph> add(const FramePoses& frame);

  // The analysis of everything received, equal to analyze_demonstration on the same pose stream,
  // with the demonstration's name on its graphs, segmentation and plan. Its graphs of frames from
  // final_frames() on were not returned by add(). Throws what analyze_demonstration throws.
  [[nodiscard]] AnalysisResult finish() const;

  [[nodiscard]] const std::string& demonstration() const noexcept { return demonstration_; }
  [[nodiscard]] bool ended() const noexcept { return ended_; }
  // The graphs of every frame below this one have been returned by add().
  [[nodiscard]] std::uint64_t final_frames() const noexcept { return final_frames_; }
  // Frames a graph waits for after its own before add() returns it (docs/algorithm.md, "Distances": h_d at k needs
  // d_avg up to k + window_after, which needs poses up to k + 2 window_after; a detection gap
  // of up to max_gap may still be filled; robust mode smooths over up to
  // max_smoothing_half_width frames more).
  [[nodiscard]] std::uint64_t lag_frames() const noexcept;
  // How many times add() analysed its trailing context, and how many frames that took in all.
  [[nodiscard]] std::uint64_t context_analyses() const noexcept { return context_analyses_; }
  [[nodiscard]] std::uint64_t context_frames_analysed() const noexcept { return context_frames_analysed_; }

 private:
  [[nodiscard]] bool accept_frame(const FramePoses& frame);
  [[nodiscard]] std::vector<SceneGraph> graphs_of_context(std::uint64_t start);
  [[nodiscard]] std::uint64_t context_margin_frames() const noexcept;

  SceneDescription scene_;
  AnalysisParameters parameters_;
  std::string demonstration_;
  PoseStream poses_;  // every sample of a scene element, in frame order
  std::set<std::string> ignored_elements_;
  std::optional<std::uint64_t> last_frame_;  // the last frame accepted
  bool ended_{false};
  std::uint64_t final_frames_{0};
  std::optional<std::uint64_t> last_idle_frame_;  // latest final frame where no hand had a graph
  std::uint64_t context_analyses_{0};
  std::uint64_t context_frames_analysed_{0};
};

}  // namespace showme::analysis
