#include "dds_ports.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "showme/dds/sample_source.hpp"
#include "showme/dds/topic_names.hpp"

namespace showme::analysis {

DdsFrameSource::DdsFrameSource(const dds::Participant& participant) : poses_(participant, dds::topics::kElementPoses) {}

std::vector<Sourced<FramePoses>> DdsFrameSource::take(std::chrono::milliseconds timeout) {
  (void)poses_.wait_for_data(timeout);
  return dds::take_sourced(poses_);
}

SourceLiveliness DdsFrameSource::take_liveliness() { return dds::take_source_liveliness(poses_); }

DdsAnalysisPublisher::DdsAnalysisPublisher(const dds::Participant& participant)
    : graphs_(participant, dds::topics::kSceneGraphs),
      segmentations_(participant, dds::topics::kSegmentations),
      plans_(participant, dds::topics::kTaskPlans) {}

void DdsAnalysisPublisher::finished(const std::string& demonstration, const AnalysisResult& result) {
  fmt::print("showme-analysis: '{}': {} activities, {} scene graphs\n", demonstration,
             result.segmentation.activities.size(), result.scene_graphs.size());
  std::fflush(stdout);
}

}  // namespace showme::analysis
