#include "showme/evaluation/perceived_demonstration.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <system_error>

#include "showme/core/error.hpp"
#include "showme/perception/perception_pipeline.hpp"
#include "showme/video_synthesis/demonstration_renderer.hpp"
#include "showme/video_synthesis/scene_framing.hpp"

namespace showme::evaluation {
namespace {

// Removes the directory when the scope ends, however it ends.
class ScratchDirectory {
 public:
  explicit ScratchDirectory(std::filesystem::path path) : path_(std::move(path)) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code error;
    std::filesystem::remove_all(path_, error);
    if (error) spdlog::warn("{}: cannot remove: {}", path_.string(), error.message());
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace

PoseStream perceive_rendered_demonstration(const dataset::Demonstration& demonstration,
                                           const std::filesystem::path& work_directory) {
  const ScratchDirectory scratch(work_directory);
  video_synthesis::RenderOptions options;
  options.effects.seed = demonstration.spec.seed;
  video_synthesis::frame_camera_over(demonstration.poses, demonstration.scene, options);
  const auto written =
      video_synthesis::render_video(demonstration.poses, demonstration.scene, options, scratch.path() / "video.mp4");

  perception::PerceptionOptions perception_options;
  perception_options.demonstration = demonstration.id;
  perception::PerceptionPipeline pipeline(perception::read_camera_calibration(written.calibration),
                                          perception::read_marker_map(written.marker_map), perception_options);
  auto source = perception::VideoSource::open_file(written.video);
  PoseStream perceived;
  while (auto frame = source.next()) {
    const FramePoses poses = pipeline.perceive(*frame);
    for (const auto& element : poses.elements) {
      perceived.samples.push_back(
          {static_cast<std::int64_t>(poses.frame), poses.time_s, element.name, element.pose, 0});
    }
  }
  if (perceived.samples.empty()) {
    throw Error(fmt::format("{}: perception found no element in {} frames of the rendered video", demonstration.id,
                            written.frames));
  }
  return perceived;
}

}  // namespace showme::evaluation
