// The analysis service's logic, whatever carries its frames: every demonstration (the stream's
// key) analysed at once with its own StreamingAnalysis, each frame's scene graphs published as they
// become final, and at the end of a stream the segmentation and the task plan. A publisher lost
// mid-stream is waited for, and its replay from the start resumes the analysis; with a state
// directory the finished segmentations survive a restart and are published again. No DDS here:
// the service (service/) gives it DDS ports, the tests in-memory ones.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "showme/analysis/analysis_parameters.hpp"
#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/analysis/streaming_analysis.hpp"
#include "showme/core/element_poses.hpp"
#include "showme/core/sample_source.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/core/scene_graph.hpp"
#include "showme/core/segmentation.hpp"
#include "showme/core/task_plan.hpp"

namespace showme::analysis {

// Where the frames come from.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The frames that arrived, oldest first, each with its publisher; waits up to `timeout` for
  // the first when none is there.
  [[nodiscard]] virtual std::vector<Sourced<FramePoses>> take(std::chrono::milliseconds timeout) = 0;
  // The publishers lost since the last call, and how many are alive.
  [[nodiscard]] virtual SourceLiveliness take_liveliness() = 0;
};

// Where the results go. Segmentations and plans are latched: a late subscriber still gets them.
class AnalysisPublisher {
 public:
  virtual ~AnalysisPublisher() = default;
  virtual void publish(const SceneGraph& graph) = 0;
  virtual void publish(const Segmentation& segmentation) = 0;
  virtual void publish(const TaskPlan& plan) = 0;
  // A demonstration's analysis is finished and its results published.
  virtual void finished(const std::string& /*demonstration*/, const AnalysisResult& /*result*/) {}
};

struct AnalysisServiceOptions {
  AnalysisParameters parameters;
  std::optional<SceneDescription> scene;              // of every demonstration without its own
  std::map<std::string, SceneDescription> scene_for;  // by demonstration
  std::string state_dir;                              // keeps each finished segmentation; empty: none kept
  std::string out_dir;  // receives `showme analyze`'s files per demonstration; empty: none
};

// "DEMONSTRATION=FILE" (the service's --scene-for) as the demonstration and its scene read from
// FILE. Throws InvalidInputError for another form, or what read_scene_description throws.
[[nodiscard]] std::pair<std::string, SceneDescription> read_scene_for(const std::string& entry);

// Not thread safe: one thread calls step().
class AnalysisService {
 public:
  // With a state directory (created if missing), publishes the segmentation and the plan of
  // every segmentation stored there; a file that does not parse is logged and skipped.
  AnalysisService(AnalysisServiceOptions options, FrameSource& frames, AnalysisPublisher& publisher);

  // Takes what arrived within `timeout` and analyses it, then looks for lost publishers. A
  // demonstration that fails, or has no scene, is logged and ignored until its end of stream.
  void step(std::chrono::milliseconds timeout);

  // Logs every demonstration that is still running (at shutdown).
  void report_unfinished() const;

 private:
  // Where a running demonstration's stream is and who publishes it.
  struct Source {
    SourceId writer{0};
    std::uint64_t last_frame{0};
    bool interrupted{false};
    std::uint64_t skipped{0};  // frames sent again since the interruption
  };

  void handle(const FramePoses& frame);
  void report_lost_sources();
  [[nodiscard]] bool resumed(const FramePoses& frame, SourceId writer);
  void refuse(const std::string& name, const FramePoses& frame);
  [[nodiscard]] const SceneDescription* scene_for(const std::string& name) const;
  void finish(const StreamingAnalysis& analysis);
  void republish_state();

  AnalysisServiceOptions options_;
  FrameSource& frames_;
  AnalysisPublisher& publisher_;
  std::map<std::string, std::vector<SceneGraph>> streamed_;  // by demonstration, until it ends
  std::map<std::string, std::unique_ptr<StreamingAnalysis>> running_;
  std::set<std::string> refused_;  // failed or without a scene: ignored until their end of stream
  std::map<std::string, Source> sources_;
};

}  // namespace showme::analysis
