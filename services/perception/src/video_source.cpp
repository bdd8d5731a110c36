#include "showme/perception/video_source.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <opencv2/videoio.hpp>

#include <chrono>
#include <cmath>
#include <string_view>
#include <system_error>

#include "showme/core/error.hpp"

namespace showme::perception {
namespace {

constexpr double kDefaultFps = 30.0;
constexpr double kMaxFps = 1000.0;  // above: a container's placeholder, not a rate
constexpr int kReadRetries = 3;

bool is_number(std::string_view text) {
  return !text.empty() && text.find_first_not_of("0123456789") == std::string_view::npos;
}

}  // namespace

struct VideoSource::Impl {
  cv::VideoCapture capture;
  std::string name;
  bool live{false};
  double fps{kDefaultFps};
  cv::Size frame_size;
  std::optional<std::int64_t> announced;
  bool truncated{false};
  bool ended{false};

  std::chrono::steady_clock::time_point opened_at{std::chrono::steady_clock::now()};
  std::optional<VideoFrame> pending;  // the first frame, read when opening to prove there is one
  std::int64_t frames_read{0};
  std::int64_t last_index{-1};
  std::optional<double> first_msec;
  bool container_times{true};  // until a frame shows the container gives none
  bool live_buffer_times{false};

  // One frame from the capture, or nullopt at its end or on a decoder error.
  std::optional<VideoFrame> read() {
    cv::Mat image;
    try {
      if (!capture.read(image) || image.empty()) return std::nullopt;
    } catch (const cv::Exception& error) {
      spdlog::warn("{}: the decoder failed after frame {}: {}", name, last_index, error.what());
      return std::nullopt;
    }
    VideoFrame frame;
    frame.image = std::move(image);
    double msec = capture.get(cv::CAP_PROP_POS_MSEC);
    if (live) {
      // V4L2 reports the driver's capture time of each buffer; a driver that gives none gets the
      // time the frame reached us, late by its queueing but on the same clock for every frame.
      if (frames_read == 0) live_buffer_times = std::isfinite(msec) && msec > 0.0;
      if (!live_buffer_times) {
        msec = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - opened_at).count();
      }
    }
    if (!first_msec) first_msec = msec;
    if (frames_read > 0 && !(msec > *first_msec)) container_times = false;  // every frame at 0: none given
    const double since_first_s = (msec - *first_msec) / 1000.0;
    std::int64_t index = frames_read;
    if (container_times && std::isfinite(since_first_s)) {
      index = static_cast<std::int64_t>(std::llround(since_first_s * fps));
    }
    // Never backwards, never twice: a container's odd time stamp is not worth a broken stream.
    if (index <= last_index) index = last_index + 1;
    frame.index = index;
    frame.time_s = container_times && std::isfinite(since_first_s) && index == std::llround(since_first_s * fps)
                       ? since_first_s
                       : static_cast<double>(index) / fps;
    last_index = index;
    ++frames_read;
    return frame;
  }
};

VideoSource::VideoSource(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VideoSource::~VideoSource() = default;
VideoSource::VideoSource(VideoSource&&) noexcept = default;
VideoSource& VideoSource::operator=(VideoSource&&) noexcept = default;

VideoSource VideoSource::open_file(const std::filesystem::path& path) {
  auto impl = std::make_unique<Impl>();
  impl->name = path.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InvalidInputError(fmt::format("{}: no such video file", impl->name));
  }
  try {
    impl->capture.open(path.string(), cv::CAP_FFMPEG);
  } catch (const cv::Exception&) {
    // Reported below as a file that cannot be opened.
  }
  if (!impl->capture.isOpened()) {
    throw InvalidInputError(
        fmt::format("{}: not a video OpenCV's FFmpeg backend can open (damaged, truncated before its index, "
                    "or not a video)",
                    impl->name));
  }
  const double fps = impl->capture.get(cv::CAP_PROP_FPS);
  if (std::isfinite(fps) && fps > 0.0 && fps <= kMaxFps) {
    impl->fps = fps;
  } else {
    spdlog::warn("{}: the container gives no frame rate; assuming {} frames/s", impl->name, kDefaultFps);
  }
  const double count = impl->capture.get(cv::CAP_PROP_FRAME_COUNT);
  if (std::isfinite(count) && count >= 1.0) impl->announced = static_cast<std::int64_t>(std::llround(count));
  impl->pending = impl->read();
  if (!impl->pending)
    throw InvalidInputError(fmt::format("{}: the video has no frame that can be decoded", impl->name));
  impl->frame_size = impl->pending->image.size();
  return VideoSource(std::move(impl));
}

VideoSource VideoSource::open_camera(const std::string& device) {
  auto impl = std::make_unique<Impl>();
  impl->name = device;
  impl->live = true;
  try {
    if (is_number(device) && device.size() <= 4) {
      impl->capture.open(std::stoi(device), cv::CAP_V4L2);
    } else {
      impl->capture.open(device, cv::CAP_V4L2);
    }
  } catch (const std::exception&) {
    // cv::Exception from the backend: reported below as a camera that cannot be opened.
  }
  if (!impl->capture.isOpened()) throw InvalidInputError(fmt::format("{}: cannot open the camera (V4L2)", device));
  const double fps = impl->capture.get(cv::CAP_PROP_FPS);
  if (std::isfinite(fps) && fps > 0.0 && fps <= kMaxFps) impl->fps = fps;
  impl->opened_at = std::chrono::steady_clock::now();
  impl->pending = impl->read();
  if (!impl->pending) throw InvalidInputError(fmt::format("{}: the camera gives no frame", device));
  impl->frame_size = impl->pending->image.size();
  return VideoSource(std::move(impl));
}

std::optional<VideoFrame> VideoSource::next() {
  Impl& impl = *impl_;
  if (impl.pending) {
    std::optional<VideoFrame> first = std::move(impl.pending);
    impl.pending.reset();
    return first;
  }
  if (impl.ended) return std::nullopt;
  auto frame = impl.read();
  // A frame the decoder cannot read is not yet the end when the container announces more: the
  // next ones may decode (their time stamps then leave the gap).
  for (int retry = 0;
       !frame && !impl.live && retry < kReadRetries && impl.announced && impl.last_index + 1 < *impl.announced;
       ++retry) {
    frame = impl.read();
  }
  if (frame) {
    if (frame->image.size() != impl.frame_size) {
      spdlog::warn("{}: frame {} is {}x{}, the video's first was {}x{}: the stream ends here", impl.name, frame->index,
                   frame->image.cols, frame->image.rows, impl.frame_size.width, impl.frame_size.height);
      impl.ended = true;
      impl.truncated = true;
      return std::nullopt;
    }
    return frame;
  }
  impl.ended = true;
  // A container's frame count is an estimate for some formats (from duration × rate): a frame or
  // two short is the end, not damage.
  if (impl.announced && impl.last_index + 1 < *impl.announced - 1) {
    impl.truncated = true;
    spdlog::warn(
        "{}: the video ends after frame {} of the {} its container announces (truncated or damaged); the frames "
        "read so far are kept",
        impl.name, impl.last_index, *impl.announced);
  }
  return std::nullopt;
}

bool VideoSource::is_live() const { return impl_->live; }
double VideoSource::fps() const { return impl_->fps; }
cv::Size VideoSource::frame_size() const { return impl_->frame_size; }
std::optional<std::int64_t> VideoSource::announced_frames() const { return impl_->announced; }
bool VideoSource::truncated() const { return impl_->truncated; }
const std::string& VideoSource::name() const { return impl_->name; }

}  // namespace showme::perception
