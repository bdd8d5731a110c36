// `showme perceive` as the real binary: rendered mp4 and avi videos give back the poses they were
// rendered from, with rows absent exactly where an element was out of view; bad input (an
// unreadable or truncated video, a calibration missing a key, a marker id listed twice, a marker
// the map does not list) gives one clear line and never a crash, and
// leaves nothing half-written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/videoio.hpp>

#include <csignal>
#include <thread>

#include "child_process.hpp"
#include "command_runner.hpp"
#include "rendered_scenes.hpp"
#include "showme/core/pose_stream.hpp"
#include "showme/perception/marker_map.hpp"
#include "showme/perception/video_source.hpp"
#include "showme/video_synthesis/demonstration_renderer.hpp"

namespace showme::perception {
namespace {

namespace fs = std::filesystem;
using showme::testing::CommandResult;
using showme::testing::run_command;

const fs::path kShowme{SHOWME_BINARY};
constexpr std::chrono::seconds kTimeout{300};
constexpr int kFrames = 45;
constexpr int kLeave = 15;  // the hand is out of view for frames [kLeave, kBack)
constexpr int kBack = 27;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Nothing but `expected` in the directory: no partial file left behind.
std::set<std::string> names_in(const fs::path& directory) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(directory)) names.insert(entry.path().filename().string());
  return names;
}

class PerceiveCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    directory_ = fs::temp_directory_path() / ("showme_perceive_" + std::to_string(::getpid()));
    fs::create_directories(directory_ / "videos");
    clip_ = testing::scripted_clip(kFrames, kLeave, kBack);
    for (const char* extension : {".mp4", ".avi"}) {
      (void)video_synthesis::render_video(clip_.poses, clip_.scene, video_synthesis::RenderOptions{},
                                          directory_ / "videos" / (std::string("clip") + extension));
    }
  }
  static void TearDownTestSuite() { fs::remove_all(directory_); }

  void SetUp() override {
    work_ = directory_ / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(work_);
  }

  static fs::path video(const std::string& extension) { return directory_ / "videos" / ("clip" + extension); }
  static fs::path calibration() { return directory_ / "videos" / "clip_calibration.yaml"; }
  static fs::path markers() { return directory_ / "videos" / "clip_markers.yaml"; }

  static CommandResult perceive(const fs::path& video_path, const fs::path& out, const fs::path& calib = calibration(),
                                const fs::path& map = markers(), std::vector<std::string> extra = {}) {
    std::vector<std::string> arguments{"perceive",   "--video",      video_path.string(),
                                       "--calib",    calib.string(), "--markers",
                                       map.string(), "--out",        out.string()};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return run_command(kShowme.string(), arguments, kTimeout);
  }

  // The one line of a failed run: "showme: ..." on stderr, nothing on stdout.
  static std::string single_error(const CommandResult& result) {
    EXPECT_EQ(result.exit_status, 1) << result.standard_error;
    const auto lines = lines_of(result.standard_error);
    EXPECT_EQ(lines.size(), 1U) << result.standard_error;
    EXPECT_TRUE(result.standard_output.empty()) << result.standard_output;
    return lines.empty() ? std::string() : lines.front();
  }

  static inline fs::path directory_;
  static inline testing::ScriptedClip clip_;
  fs::path work_;
};

TEST_F(PerceiveCommand, RecoversTheRenderedPosesFromAnMp4AndAnAvi) {
  std::map<std::pair<std::int64_t, std::string>, Pose> truth;
  for (const auto& sample : clip_.poses.samples) truth[{sample.frame, sample.element}] = sample.pose;
  for (const char* extension : {".mp4", ".avi"}) {
    const fs::path out = work_ / (std::string("poses") + extension + ".csv");
    const CommandResult result = perceive(video(extension), out);
    ASSERT_EQ(result.exit_status, 0) << result.standard_error;
    EXPECT_TRUE(lines_of(result.standard_error).empty()) << result.standard_error;
    EXPECT_TRUE(contains(result.standard_output, "perceived 45 frames")) << result.standard_output;
    const PoseStream perceived = read_pose_stream(out);
    std::set<std::pair<std::int64_t, std::string>> rows;
    std::vector<double> errors;
    for (const auto& sample : perceived.samples) {
      rows.insert({sample.frame, sample.element});
      const auto expected = truth.find({sample.frame, sample.element});
      ASSERT_NE(expected, truth.end()) << extension << ": a row for " << sample.element << " in frame " << sample.frame
                                       << ", where it was out of view";
      errors.push_back((sample.pose.position - expected->second.position).norm());
      EXPECT_NEAR(sample.time_s, static_cast<double>(sample.frame) / 30.0, 1e-6);
    }
    // Every element in view (and nothing covers anything in this clip) has its row in every frame.
    for (const auto& [key, pose] : truth)
      EXPECT_TRUE(rows.contains(key)) << extension << ": no row for " << key.second << " in frame " << key.first;
    std::sort(errors.begin(), errors.end());
    ASSERT_FALSE(errors.empty());
    std::cout << extension << ": " << errors.size() << " rows, position error median "
              << 1000.0 * errors[errors.size() / 2] << " mm, max " << 1000.0 * errors.back() << " mm\n";
    EXPECT_LT(errors[errors.size() / 2], 0.003) << extension;
    EXPECT_LT(errors.back(), 0.010) << extension;
    EXPECT_EQ(names_in(work_).count(out.filename().string()), 1U);
  }
  EXPECT_EQ(names_in(work_).size(), 2U) << "only the two outputs";
}

TEST_F(PerceiveCommand, WritesADebugVideoOfEveryFrame) {
  const fs::path debug = work_ / "debug.mp4";
  const CommandResult result =
      perceive(video(".mp4"), work_ / "poses.csv", calibration(), markers(), {"--debug-video", debug.string()});
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  auto source = VideoSource::open_file(debug);
  int frames = 0;
  while (source.next()) ++frames;
  EXPECT_EQ(frames, kFrames);
  EXPECT_EQ(names_in(work_), (std::set<std::string>{"debug.mp4", "poses.csv"}));
}

TEST_F(PerceiveCommand, AnUnreadableVideoIsOneErrorNamingIt) {
  const fs::path fake = work_ / "holiday.mp4";
  write_text(fake, "this is not a video\n");
  const std::string line = single_error(perceive(fake, work_ / "poses.csv"));
  EXPECT_TRUE(line.starts_with("showme: ")) << line;
  EXPECT_TRUE(contains(line, fake.string())) << line;
  // A path that is not there is a usage error, caught with the command line.
  const CommandResult missing = perceive(work_ / "nowhere.avi", work_ / "poses.csv");
  EXPECT_EQ(missing.exit_status, 2);
  const auto lines = lines_of(missing.standard_error);
  ASSERT_EQ(lines.size(), 2U) << missing.standard_error;
  EXPECT_TRUE(contains(lines[0], "nowhere.avi")) << lines[0];
  EXPECT_EQ(lines[1], "see `showme perceive --help`");
  EXPECT_EQ(names_in(work_), (std::set<std::string>{"holiday.mp4"}));
}

// The rows up to the cut are written, valid, and the same as those of the whole video.
TEST_F(PerceiveCommand, AnAviCutInHalfGivesTheRowsUpToTheCutWithAWarning) {
  const std::string bytes = read_text(video(".avi"));
  const fs::path cut = work_ / "cut.avi";
  write_text(cut, bytes.substr(0, bytes.size() / 2));
  const fs::path whole_out = work_ / "whole.csv";
  ASSERT_EQ(perceive(video(".avi"), whole_out).exit_status, 0);
  const fs::path out = work_ / "cut.csv";
  const CommandResult result = perceive(cut, out);
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  const auto warnings = lines_of(result.standard_error);
  ASSERT_EQ(warnings.size(), 1U) << result.standard_error;
  EXPECT_TRUE(contains(warnings[0], "truncated")) << warnings[0];
  EXPECT_TRUE(contains(result.standard_output, "ended early")) << result.standard_output;
  const PoseStream partial = read_pose_stream(out);  // throws if not a valid stream
  const PoseStream whole = read_pose_stream(whole_out);
  ASSERT_FALSE(partial.samples.empty());
  const std::int64_t last = partial.samples.back().frame;
  EXPECT_GT(last, 5);
  EXPECT_LT(last, kFrames - 5);
  std::size_t compared = 0;
  for (const auto& sample : partial.samples) {
    if (sample.frame >= last) break;  // the last frame read may be part decoded
    const auto same = std::find_if(whole.samples.begin(), whole.samples.end(), [&](const PoseSample& s) {
      return s.frame == sample.frame && s.element == sample.element;
    });
    ASSERT_NE(same, whole.samples.end());
    EXPECT_EQ(sample, *same);
    ++compared;
  }
  EXPECT_GT(compared, 10U);
}

// An mp4 keeps its index at its end: cut, FFmpeg cannot open it at all.
TEST_F(PerceiveCommand, AnMp4CutInHalfIsOneErrorAndWritesNothing) {
  const std::string bytes = read_text(video(".mp4"));
  const fs::path cut = work_ / "cut.mp4";
  write_text(cut, bytes.substr(0, bytes.size() / 2));
  const std::string line = single_error(perceive(cut, work_ / "poses.csv"));
  EXPECT_TRUE(contains(line, cut.string())) << line;
  EXPECT_TRUE(contains(line, "truncated")) << line;
  EXPECT_EQ(names_in(work_), (std::set<std::string>{"cut.mp4"}));
}

TEST_F(PerceiveCommand, ACalibrationMissingAKeyIsOneErrorAndLeavesAnEarlierOutputAlone) {
  // Drop the camera_matrix block (its key line and the indented lines under it).
  std::string kept;
  bool skipping = false;
  for (const auto& line : lines_of(read_text(calibration()))) {
    if (line.starts_with("camera_matrix:")) {
      skipping = true;
      continue;
    }
    if (skipping && line.starts_with(" ")) continue;
    skipping = false;
    kept += line + "\n";
  }
  const fs::path broken = work_ / "calibration.yaml";
  write_text(broken, kept);
  const fs::path out = work_ / "poses.csv";
  write_text(out, "earlier output\n");
  const std::string line = single_error(perceive(video(".mp4"), out, broken));
  EXPECT_TRUE(contains(line, broken.string())) << line;
  EXPECT_TRUE(contains(line, "camera_matrix")) << line;
  EXPECT_EQ(read_text(out), "earlier output\n");
  EXPECT_EQ(names_in(work_), (std::set<std::string>{"calibration.yaml", "poses.csv"}));
}

TEST_F(PerceiveCommand, AMarkerIdListedTwiceInTheMapIsOneError) {
  std::string map = read_text(markers());
  const auto first = map.find("  - {id: 1,");
  ASSERT_NE(first, std::string::npos) << map;
  const auto end = map.find('\n', first);
  std::string twice = map.substr(first, end - first + 1);
  twice.replace(twice.find("element: "), 9, "element: spare_");
  map += twice;
  const fs::path broken = work_ / "markers.yaml";
  write_text(broken, map);
  const std::string line = single_error(perceive(video(".mp4"), work_ / "poses.csv", calibration(), broken));
  EXPECT_TRUE(contains(line, broken.string())) << line;
  EXPECT_TRUE(contains(line, "id 1")) << line;
  EXPECT_EQ(names_in(work_), (std::set<std::string>{"markers.yaml"}));
}

// The plate's marker is in the video but not in the map: ignored, counted, reported once.
TEST_F(PerceiveCommand, AMarkerTheMapDoesNotListIsIgnoredCountedAndReportedOnce) {
  std::string map;
  int plate_id = -1;
  for (const auto& line : lines_of(read_text(markers()))) {
    if (contains(line, "element: plate")) {
      plate_id = std::stoi(line.substr(line.find("id: ") + 4));
      continue;
    }
    map += line + "\n";
  }
  ASSERT_GE(plate_id, 0);
  const fs::path without_plate = work_ / "markers.yaml";
  write_text(without_plate, map);
  const fs::path out = work_ / "poses.csv";
  const CommandResult result = perceive(video(".mp4"), out, calibration(), without_plate);
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  const auto warnings = lines_of(result.standard_error);
  ASSERT_EQ(warnings.size(), 1U) << result.standard_error;
  EXPECT_TRUE(contains(warnings[0], "marker id " + std::to_string(plate_id) + " is not in the marker map"))
      << warnings[0];
  EXPECT_TRUE(contains(result.standard_output, "not in the map, ignored: " + std::to_string(plate_id) + " (45 frames)"))
      << result.standard_output;
  const PoseStream perceived = read_pose_stream(out);
  std::set<std::string> elements;
  for (const auto& sample : perceived.samples) elements.insert(sample.element);
  EXPECT_EQ(elements, (std::set<std::string>{"hand", "cup", "book"}));
}

// As `analyze` does with its output directory.
TEST_F(PerceiveCommand, AMissingOutputDirectoryIsCreated) {
  const fs::path out = work_ / "no" / "such" / "poses.csv";
  const CommandResult result = perceive(video(".mp4"), out);
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  EXPECT_FALSE(read_pose_stream(out).samples.empty());
  EXPECT_EQ(names_in(out.parent_path()), (std::set<std::string>{"poses.csv"}));
}

// Ctrl-C halfway through a long video: the rows perceived until then are written, whole and
// valid and marked partial, and the debug video is closed properly too.
TEST_F(PerceiveCommand, AnInterruptionWritesWhatWasPerceivedSoFar) {
  constexpr int kLongFrames = 400;
  video_synthesis::DemonstrationRenderer renderer(clip_.poses, clip_.scene, video_synthesis::RenderOptions{});
  const cv::Mat frame = renderer.render(0);
  const fs::path long_video = work_ / "long.avi";
  {
    cv::VideoWriter writer(long_video.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30.0,
                           frame.size());
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < kLongFrames; ++i) writer.write(frame);
  }
  const fs::path out = work_ / "poses.csv";
  const fs::path debug = work_ / "debug.avi";
  showme::testing::ChildProcess child(
      kShowme.string(), {"perceive", "--video", long_video.string(), "--calib", calibration().string(), "--markers",
                         markers().string(), "--out", out.string(), "--debug-video", debug.string()});
  // The debug video grows frame by frame under its partial name: once it has, perception is under way.
  const auto started = [&] {
    for (const auto& entry : fs::directory_iterator(work_)) {
      const std::string name = entry.path().filename().string();
      if (name.starts_with(".debug.partial-") && fs::file_size(entry.path()) > 0) return true;
    }
    return false;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!started() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(started());
  ASSERT_EQ(::kill(child.pid(), SIGINT), 0);
  std::string summary;
  while (auto line = child.read_line(std::chrono::seconds(120))) summary += *line;
  // A file cut short is partial: it says so, in the CSV too, and the status is 128 + SIGINT.
  ASSERT_EQ(child.wait_for_exit(std::chrono::seconds(120)), 130);
  EXPECT_TRUE(contains(summary, "(interrupted by SIGINT at frame ")) << summary;
  EXPECT_TRUE(contains(read_text(out), "# partial: interrupted by SIGINT at frame "));
  const PoseStream perceived = read_pose_stream(out);
  ASSERT_FALSE(perceived.samples.empty());
  const std::int64_t last = perceived.samples.back().frame;
  EXPECT_LT(last, kLongFrames - 1) << "the signal came after the end";
  EXPECT_EQ(perceived.samples.size(), static_cast<std::size_t>(4 * (last + 1)))
      << "four elements in every frame up to the last";
  auto source = VideoSource::open_file(debug);
  int frames = 0;
  while (source.next()) ++frames;
  EXPECT_EQ(frames, last + 1);
  EXPECT_EQ(names_in(work_), (std::set<std::string>{"long.avi", "poses.csv", "debug.avi"}));
}

TEST_F(PerceiveCommand, VideoAndCameraAreOneOrTheOther) {
  const CommandResult neither = run_command(kShowme.string(),
                                            {"perceive", "--calib", calibration().string(), "--markers",
                                             markers().string(), "--out", (work_ / "p.csv").string()},
                                            kTimeout);
  EXPECT_NE(neither.exit_status, 0);
  EXPECT_TRUE(contains(neither.standard_error, "--video")) << neither.standard_error;
  const fs::path no_camera = work_ / "video99";
  const std::string line =
      single_error(run_command(kShowme.string(),
                               {"perceive", "--camera", no_camera.string(), "--calib", calibration().string(),
                                "--markers", markers().string(), "--out", (work_ / "p.csv").string()},
                               kTimeout));
  EXPECT_TRUE(contains(line, no_camera.string() + ": cannot open the camera")) << line;
  EXPECT_TRUE(names_in(work_).empty());
}

}  // namespace
}  // namespace showme::perception
