// Frames for perception from a video file (anything OpenCV's FFmpeg backend reads: mp4, avi, ...)
// or a live V4L2 camera, each with the index and time stamp the source gave it, so a frame the
// decoder drops leaves a gap in the pose stream instead of shifting every later frame.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace showme::perception {

struct VideoFrame {
  // From the time stamps: round(time_s · fps), so a frame the decoder or the camera dropped leaves
  // a gap; counted from 0 only for a file whose frames carry no time stamps. Always increasing.
  std::int64_t index{0};
  // Seconds from the first frame: CAP_PROP_POS_MSEC (a live camera's buffer time, or the time the
  // frame arrived when the driver gives none), or index / fps when the container gives none.
  double time_s{0.0};
  cv::Mat image;  // BGR, CV_8UC3
};

// RAII over one cv::VideoCapture. Move-only; not thread-safe.
class VideoSource {
 public:
  // Throws InvalidInputError naming the file when it does not exist, the backend cannot open it,
  // or its first frame cannot be decoded.
  [[nodiscard]] static VideoSource open_file(const std::filesystem::path& path);
  // A V4L2 device ("/dev/video0") or its number ("0"). Throws InvalidInputError naming the device
  // when it cannot be opened or gives no frame.
  [[nodiscard]] static VideoSource open_camera(const std::string& device);

  ~VideoSource();
  VideoSource(VideoSource&&) noexcept;
  VideoSource& operator=(VideoSource&&) noexcept;
  VideoSource(const VideoSource&) = delete;
  VideoSource& operator=(const VideoSource&) = delete;

  // The next frame; nullopt at the end of the stream. A file that ends before the frame count its
  // container announces (a truncated or damaged file) ends the stream with one warning (spdlog)
  // and truncated() true; a decoder error never escapes as an exception.
  [[nodiscard]] std::optional<VideoFrame> next();

  [[nodiscard]] bool is_live() const;
  [[nodiscard]] double fps() const;  // the container's rate; 30 when it gives none
  [[nodiscard]] cv::Size frame_size() const;
  // Frames the container announces; nullopt for a live camera or when the container does not say.
  [[nodiscard]] std::optional<std::int64_t> announced_frames() const;
  [[nodiscard]] bool truncated() const;           // the stream ended before announced_frames()
  [[nodiscard]] const std::string& name() const;  // the file or device, for messages

 private:
  struct Impl;
  explicit VideoSource(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace showme::perception
