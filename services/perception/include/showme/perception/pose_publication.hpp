// The perception service's stream, whatever carries it: every frame of a video source perceived
// and published as it comes, then one sample marking the end, so that a subscriber knows it has
// everything. No DDS here: the service gives it its DDS writer.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "showme/core/element_poses.hpp"
#include "showme/perception/perception_pipeline.hpp"
#include "showme/perception/video_source.hpp"

namespace showme::perception {

// Where the poses go.
class FramePosesSink {
 public:
  virtual ~FramePosesSink() = default;
  virtual void publish(const FramePoses& poses) = 0;
};

struct PublicationOptions {
  std::string demonstration;  // of the end-of-stream sample (the pipeline names the others)
  bool realtime{false};       // each frame published at its time stamp from the start, not at once
};

// Perceives and publishes the frames of `source` until it ends or `stop_requested` returns true
// (looked at before each frame), then publishes the end of the stream (or of a stopped live one):
// no elements, one frame after the last, end_of_stream. Returns the frames published, the end
// not counted. Throws what the pipeline throws.
[[nodiscard]] std::uint64_t publish_perceived(VideoSource& source, PerceptionPipeline& pipeline, FramePosesSink& sink,
                                              const PublicationOptions& options,
                                              const std::function<bool()>& stop_requested);

}  // namespace showme::perception
