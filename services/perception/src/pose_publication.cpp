#include "showme/perception/pose_publication.hpp"

#include <chrono>
#include <optional>
#include <thread>
#include <utility>

namespace showme::perception {

std::uint64_t publish_perceived(VideoSource& source, PerceptionPipeline& pipeline, FramePosesSink& sink,
                                const PublicationOptions& options, const std::function<bool()>& stop_requested) {
  using namespace std::chrono;
  const auto started = steady_clock::now();
  std::uint64_t published = 0;
  std::optional<FramePoses> last;
  while (!stop_requested()) {
    auto frame = source.next();
    if (!frame) break;
    if (options.realtime) std::this_thread::sleep_until(started + duration<double>(frame->time_s));
    FramePoses poses = pipeline.perceive(*frame);
    sink.publish(poses);
    ++published;
    last = std::move(poses);
  }
  FramePoses end;
  end.demonstration = options.demonstration;
  end.frame = last ? last->frame + 1 : 0;
  end.time_s = last ? last->time_s + 1.0 / source.fps() : 0.0;
  end.end_of_stream = true;
  sink.publish(end);
  return published;
}

}  // namespace showme::perception
