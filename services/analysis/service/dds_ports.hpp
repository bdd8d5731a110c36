// The analysis service's ports over DDS: frames from showme/v2/element_poses with their writer's
// publication handle as the source, and scene graphs, segmentations and task plans written to
// their topics (the last two latched).
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "showme/analysis/analysis_service.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/writer.hpp"

namespace showme::analysis {

class DdsFrameSource final : public FrameSource {
 public:
  explicit DdsFrameSource(const dds::Participant& participant);
  [[nodiscard]] std::vector<Sourced<FramePoses>> take(std::chrono::milliseconds timeout) override;
  [[nodiscard]] SourceLiveliness take_liveliness() override;

 private:
  dds::Reader<FramePoses> poses_;
};

class DdsAnalysisPublisher final : public AnalysisPublisher {
 public:
  explicit DdsAnalysisPublisher(const dds::Participant& participant);
  void publish(const SceneGraph& graph) override { graphs_.write(graph); }
  void publish(const Segmentation& segmentation) override { segmentations_.write(segmentation); }
  void publish(const TaskPlan& plan) override { plans_.write(plan); }
  // Says so on stdout, the line a supervisor waits for.
  void finished(const std::string& demonstration, const AnalysisResult& result) override;

 private:
  dds::Writer<SceneGraph> graphs_;
  dds::Writer<Segmentation> segmentations_;
  dds::Writer<TaskPlan> plans_;
};

}  // namespace showme::analysis
