// Frames from rendered mp4 and avi files, whole, cut in half and damaged in the middle: every
// frame with the index and time stamp the container gives it, a truncated file ending the stream
// with a warning, an unreadable one refused with its name, a lost frame leaving a gap.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "rendered_scenes.hpp"
#include "showme/core/error.hpp"
#include "showme/perception/video_source.hpp"
#include "showme/video_synthesis/demonstration_renderer.hpp"

namespace showme::perception {
namespace {

namespace fs = std::filesystem;

class VideoSourceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ::setenv("OPENCV_FFMPEG_LOGLEVEL", "0", 0);  // FFmpeg's complaints about the damaged files are expected
    directory_ = fs::temp_directory_path() / ("showme_video_source_" + std::to_string(::getpid()));
    fs::create_directories(directory_);
    const auto clip = testing::scripted_clip(30);
    for (const char* extension : {".mp4", ".avi"}) {
      (void)video_synthesis::render_video(clip.poses, clip.scene, video_synthesis::RenderOptions{},
                                          directory_ / (std::string("clip") + extension));
    }
  }
  static void TearDownTestSuite() { fs::remove_all(directory_); }

  static fs::path clip(const std::string& extension) { return directory_ / ("clip" + extension); }

  // The first `fraction` of the file's bytes, or the file with `length` bytes zeroed at its middle.
  static fs::path cut(const fs::path& path, double fraction) {
    std::string bytes = read(path);
    bytes.resize(static_cast<std::size_t>(static_cast<double>(bytes.size()) * fraction));
    return write(path, "cut_", bytes);
  }
  static fs::path damaged(const fs::path& path, std::size_t length) {
    std::string bytes = read(path);
    std::fill_n(bytes.begin() + static_cast<std::ptrdiff_t>(bytes.size() / 2), length, '\0');
    return write(path, "damaged_", bytes);
  }
  static std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  static fs::path write(const fs::path& path, const std::string& prefix, const std::string& bytes) {
    const fs::path target = directory_ / (prefix + path.filename().string());
    std::ofstream(target, std::ios::binary) << bytes;
    return target;
  }

  static std::vector<VideoFrame> all_frames(VideoSource& source) {
    std::vector<VideoFrame> frames;
    while (auto frame = source.next()) frames.push_back(std::move(*frame));
    return frames;
  }

  static inline fs::path directory_;
};

TEST_F(VideoSourceTest, RenderedMp4AndAviGiveEveryFrameWithItsIndexAndTime) {
  for (const char* extension : {".mp4", ".avi"}) {
    auto source = VideoSource::open_file(clip(extension));
    EXPECT_FALSE(source.is_live());
    EXPECT_DOUBLE_EQ(source.fps(), 30.0) << extension;
    EXPECT_EQ(source.frame_size(), cv::Size(1280, 720));
    EXPECT_EQ(source.announced_frames(), 30) << extension;
    const auto frames = all_frames(source);
    ASSERT_EQ(frames.size(), 30U) << extension;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      EXPECT_EQ(frames[i].index, static_cast<std::int64_t>(i)) << extension;
      EXPECT_NEAR(frames[i].time_s, static_cast<double>(i) / 30.0, 1e-6) << extension;
      EXPECT_EQ(frames[i].image.type(), CV_8UC3);
    }
    EXPECT_FALSE(source.truncated()) << extension;
    EXPECT_FALSE(source.next()) << "the end stays the end";
  }
}

TEST_F(VideoSourceTest, AnAviCutInHalfEndsEarlyAndKeepsTheFramesBeforeTheCut) {
  auto source = VideoSource::open_file(cut(clip(".avi"), 0.5));
  const auto frames = all_frames(source);
  EXPECT_TRUE(source.truncated());
  ASSERT_GT(frames.size(), 5U);
  EXPECT_LT(frames.size(), 30U);
  for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(frames[i].index, static_cast<std::int64_t>(i));
  // Up to the cut, the very frames of the whole file.
  auto whole = VideoSource::open_file(clip(".avi"));
  const auto reference = all_frames(whole);
  for (std::size_t i = 0; i + 1 < frames.size(); ++i)
    EXPECT_EQ(cv::norm(frames[i].image, reference[i].image, cv::NORM_INF), 0.0) << i;
}

// An mp4 keeps its index (moov) at the end: cut, it is no longer a video at all.
TEST_F(VideoSourceTest, AnMp4CutInHalfIsRefusedWithItsName) {
  const fs::path path = cut(clip(".mp4"), 0.5);
  try {
    (void)VideoSource::open_file(path);
    FAIL() << "a truncated mp4 was opened";
  } catch (const InvalidInputError& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
}

// Frames the decoder cannot read leave a gap: the later ones keep their numbers (mp4, whose
// packets carry time stamps).
TEST_F(VideoSourceTest, FramesLostInADamagedMp4LeaveAGap) {
  auto source = VideoSource::open_file(damaged(clip(".mp4"), 30000));
  const auto frames = all_frames(source);
  auto whole = VideoSource::open_file(clip(".mp4"));
  const auto reference = all_frames(whole);
  ASSERT_LT(frames.size(), 30U) << "the damage should cost frames";
  ASSERT_GT(frames.size(), 15U);
  EXPECT_EQ(frames.back().index, 29) << "frames after the damage keep their numbers";
  std::size_t first_gap = 0;
  for (std::size_t i = 1; i < frames.size() && first_gap == 0; ++i) {
    if (frames[i].index > frames[i - 1].index + 1) first_gap = i;
  }
  ASSERT_GT(first_gap, 0U) << "no gap in the indices";
  const auto same_picture = [&](const VideoFrame& frame) {
    return cv::norm(frame.image, reference[static_cast<std::size_t>(frame.index)].image, cv::NORM_INF) == 0.0;
  };
  // (The frame just before the gap may already be part damaged.)
  for (std::size_t i = 0; i + 1 < first_gap; ++i) EXPECT_TRUE(same_picture(frames[i])) << "frame " << frames[i].index;
  // Past the next key frame the pictures are whole again, under their own numbers.
  EXPECT_TRUE(same_picture(frames.back())) << "frame " << frames.back().index;
}

TEST_F(VideoSourceTest, AMissingFileOrOneThatIsNoVideoIsRefusedWithItsName) {
  const fs::path missing = directory_ / "missing.mp4";
  const fs::path text = directory_ / "notes.mp4";
  std::ofstream(text) << "not a video\n";
  for (const auto& path : {missing, text}) {
    try {
      (void)VideoSource::open_file(path);
      FAIL() << path << " was opened";
    } catch (const InvalidInputError& error) {
      EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
    }
  }
  EXPECT_THROW((void)VideoSource::open_camera((directory_ / "video99").string()), InvalidInputError);
}

}  // namespace
}  // namespace showme::perception
