// Ctrl-C (SIGINT) on the real binary: `showme run --video` stops during perception with status
// 130, keeps the poses perceived so far marked partial, and writes no analysis or replica output;
// `showme perceive` on a file does the same for its pose stream.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "showme/core/pose_stream.hpp"
#include "temporary_directory.hpp"

namespace showme {
namespace {

namespace fs = std::filesystem;

const fs::path kDemonstration = fs::path(SHOWME_EXAMPLES_DIR) / "cups_on_tray";
constexpr std::chrono::seconds kTimeout{120};

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string first_line_of(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

// `showme ARGUMENTS` with stderr into stdout (exec keeps the pid the shell's, so the signal reaches
// showme itself); SIGINT once it logs (with -v) that perception started. Returns the status and every line.
struct Interrupted {
  int status{-1};
  std::vector<std::string> lines;
};

Interrupted interrupt_during_perception(const std::vector<std::string>& arguments) {
  std::string command = "exec '" SHOWME_BINARY "'";
  for (const auto& argument : arguments) command += " '" + argument + "'";
  command += " -v";  // the "perceiving" line is a debug message (and -v goes after the subcommand)
  testing::ChildProcess child("/bin/sh", {"-c", command + " 2>&1"});
  Interrupted result;
  bool perceiving = false;
  while (!perceiving) {
    const auto line = child.read_line(kTimeout);
    if (!line) break;
    result.lines.push_back(*line);
    perceiving = contains(*line, "perceiving ");
  }
  EXPECT_TRUE(perceiving) << "no 'perceiving' line";
  // A few frames in: the signal lands inside the frame loop, not before it.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(::kill(child.pid(), SIGINT), 0);
  while (auto line = child.read_line(kTimeout)) result.lines.push_back(*line);
  result.status = child.wait_for_exit(kTimeout).value_or(-1);
  return result;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  return text;
}

TEST(Interruption, RunStopsDuringPerceptionKeepsThePartialPosesAndWritesNothingElse) {
  testing::TemporaryDirectory temporary{"showme-interrupt-run"};
  const fs::path out = temporary.path() / "out";
  const Interrupted run = interrupt_during_perception(
      {"run", "--video", (kDemonstration / "video.mp4").string(), "--calib",
       (kDemonstration / "video_calibration.yaml").string(), "--markers",
       (kDemonstration / "video_markers.yaml").string(), "--scene", (kDemonstration / "scene.yaml").string(),
       "--workcell", (kDemonstration / "workcells" / "tray_moved.yaml").string(), "--out", out.string()});
  const std::string output = joined(run.lines);
  EXPECT_EQ(run.status, 130) << output;
  for (const char* file : {"segmentation.json", "task.xml", "replica.json", "scene_graphs.jsonl", "report.html"})
    EXPECT_FALSE(fs::exists(out / file)) << file;
  ASSERT_TRUE(fs::exists(out / "poses.csv")) << output;
  EXPECT_TRUE(first_line_of(out / "poses.csv").starts_with("# partial: interrupted by SIGINT at frame "))
      << first_line_of(out / "poses.csv");
  const PoseStream poses = read_pose_stream(out / "poses.csv");  // still a valid pose stream
  EXPECT_FALSE(poses.samples.empty());
  ASSERT_FALSE(run.lines.empty());
  EXPECT_TRUE(contains(run.lines.back(), "interrupted by SIGINT during perception")) << output;
  EXPECT_TRUE(contains(run.lines.back(), "nothing analysed, planned or moved")) << output;
  EXPECT_FALSE(contains(output, "replica in")) << output;
}

TEST(Interruption, PerceivingAFileEndsPartialWithStatus130) {
  testing::TemporaryDirectory temporary{"showme-interrupt-perceive"};
  const fs::path out = temporary.path() / "new" / "poses.csv";  // its directory is created
  const Interrupted perceive =
      interrupt_during_perception({"perceive", "--video", (kDemonstration / "video.mp4").string(), "--calib",
                                   (kDemonstration / "video_calibration.yaml").string(), "--markers",
                                   (kDemonstration / "video_markers.yaml").string(), "--out", out.string()});
  const std::string output = joined(perceive.lines);
  EXPECT_EQ(perceive.status, 130) << output;
  ASSERT_TRUE(fs::exists(out)) << output;
  EXPECT_TRUE(first_line_of(out).starts_with("# partial: interrupted by SIGINT at frame ")) << first_line_of(out);
  EXPECT_FALSE(read_pose_stream(out).samples.empty());
  ASSERT_FALSE(perceive.lines.empty());
  EXPECT_TRUE(contains(perceive.lines.back(), "interrupted by SIGINT at frame")) << output;
  EXPECT_TRUE(contains(perceive.lines.back(), "marked partial")) << output;
}

}  // namespace
}  // namespace showme
