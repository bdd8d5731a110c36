#include "showme/core/pose_stream_frames.hpp"

namespace showme {

std::vector<FramePoses> frames_of(const PoseStream& poses, const std::string& demonstration, double fps) {
  std::vector<FramePoses> frames(static_cast<std::size_t>(poses.frame_count()));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    frames[i].demonstration = demonstration;
    frames[i].frame = i;
    frames[i].time_s = static_cast<double>(i) / fps;
  }
  for (const auto& sample : poses.samples) {
    auto& frame = frames[static_cast<std::size_t>(sample.frame)];
    frame.time_s = sample.time_s;
    frame.elements.push_back({sample.element, sample.pose});
  }
  FramePoses end;
  end.demonstration = demonstration;
  end.frame = frames.size();
  end.time_s = static_cast<double>(frames.size()) / fps;
  end.end_of_stream = true;
  frames.push_back(end);
  return frames;
}

}  // namespace showme
