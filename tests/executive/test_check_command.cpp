// Strict input files and `showme check`, and the same checks at the start of `showme run`: the
// real binary on the bundled demonstration's files with one mistake each, judged by its exit
// status, its one line naming the file, the line and the problem, and nothing written.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "command_runner.hpp"
#include "temporary_directory.hpp"

namespace showme {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::run_command;

const fs::path kDemonstration = fs::path(SHOWME_EXAMPLES_DIR) / "cups_on_tray";
constexpr std::chrono::seconds kTimeout{300};

std::string read_file(const fs::path& path) {
  std::ifstream input(path);
  return {std::istreambuf_iterator<char>(input), std::istreambuf_iterator<char>()};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream input(text);
  for (std::string line; std::getline(input, line);) lines.push_back(line);
  return lines;
}

// The 1-based line of `text` holding `needle`.
int line_holding(const std::string& text, const std::string& needle) {
  const auto lines = lines_of(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find(needle) != std::string::npos) return static_cast<int>(i + 1);
  }
  ADD_FAILURE() << "no line holds " << needle;
  return 0;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

class CheckCommand : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(directory_ / name) << text;
    return directory_ / name;
  }

  // `showme run` on the bundled video with the given files: it must stop before any work with
  // exit 1 and one line on stderr containing `expected`, and write nothing.
  void expect_run_refused(const fs::path& scene, const fs::path& markers, const fs::path& workcell,
                          const std::string& expected) const {
    const fs::path out = directory_ / "out";
    const CommandResult result =
        run_command(SHOWME_BINARY,
                    {"run", "--video", (kDemonstration / "video.mp4").string(), "--calib",
                     (kDemonstration / "video_calibration.yaml").string(), "--markers", markers.string(), "--scene",
                     scene.string(), "--workcell", workcell.string(), "--out", out.string()},
                    kTimeout);
    EXPECT_EQ(result.exit_status, 1) << result.standard_error;
    EXPECT_EQ(result.standard_output, "") << "no work started";
    const auto lines = lines_of(result.standard_error);
    ASSERT_EQ(lines.size(), 1U) << result.standard_error;
    EXPECT_NE(lines[0].find(expected), std::string::npos) << lines[0];
    EXPECT_FALSE(fs::exists(out)) << "nothing written";
  }

  // `showme check` with the same files: exit 1, and one line only names a problem.
  void expect_check_refused(const fs::path& scene, const fs::path& markers, const fs::path& workcell,
                            const std::string& expected) const {
    const fs::path out = directory_ / "out";
    const CommandResult result = run_command(SHOWME_BINARY,
                                             {"check", "--scene", scene.string(), "--markers", markers.string(),
                                              "--workcell", workcell.string(), "--out", out.string()},
                                             kTimeout);
    EXPECT_EQ(result.exit_status, 1) << result.standard_output << result.standard_error;
    std::vector<std::string> problems;
    for (const auto& line : lines_of(result.standard_output + result.standard_error)) {
      if (!line.starts_with("ok: ") && !line.starts_with("check: ")) problems.push_back(line);
    }
    ASSERT_EQ(problems.size(), 1U) << result.standard_output << result.standard_error;
    EXPECT_NE(problems[0].find(expected), std::string::npos) << problems[0];
    EXPECT_FALSE(fs::exists(out)) << "nothing written";
  }

  testing::TemporaryDirectory temporary_{"showme-check-test"};
  const fs::path& directory_ = temporary_.path();
  const fs::path scene_ = kDemonstration / "scene.yaml";
  const fs::path markers_ = kDemonstration / "video_markers.yaml";
  const fs::path workcell_ = kDemonstration / "workcells" / "tray_moved.yaml";
};

TEST_F(CheckCommand, TheBundledDemonstrationsInputsBelongTogether) {
  for (const char* workcell : {"tray_moved.yaml", "cups_swapped.yaml", "cups_beyond_tray.yaml"}) {
    const CommandResult result =
        run_command(SHOWME_BINARY,
                    {"check", "--scene", scene_.string(), "--markers", markers_.string(), "--workcell",
                     (kDemonstration / "workcells" / workcell).string(), "--calib",
                     (kDemonstration / "video_calibration.yaml").string(), "--video",
                     (kDemonstration / "video.mp4").string(), "--out", (directory_ / "out").string()},
                    kTimeout);
    EXPECT_EQ(result.exit_status, 0) << workcell << "\n" << result.standard_output << result.standard_error;
    EXPECT_NE(result.standard_output.find("m from the robot's base (reach "), std::string::npos)
        << result.standard_output;
    EXPECT_NE(result.standard_output.find(" checks: all passed\n"), std::string::npos) << result.standard_output;
  }
  EXPECT_FALSE(fs::exists(directory_ / "out"));
}

TEST_F(CheckCommand, AWorkcellWithYawIsRefusedAtItsLine) {
  const std::string text = read_file(workcell_);
  const auto workcell = write("yaw.yaml", replaced(text, "yaw_deg: 25", "yaw: 25"));
  const std::string expected = fmt::format("{}:{}: unknown key 'yaw' (did you mean 'yaw_deg'?)", workcell.string(),
                                           line_holding(text, "yaw_deg: 25"));
  expect_run_refused(scene_, markers_, workcell, expected);
  expect_check_refused(scene_, markers_, workcell, expected);
}

TEST_F(CheckCommand, ASceneWithSiseIsRefusedAtItsLine) {
  const std::string text = read_file(scene_);
  const auto scene = write("sise.yaml", replaced(text, "{name: cup_1, size:", "{name: cup_1, sise:"));
  const std::string expected = fmt::format("{}:{}: unknown key 'sise' (did you mean 'size'?)", scene.string(),
                                           line_holding(text, "{name: cup_1, size:"));
  expect_run_refused(scene, markers_, workcell_, expected);
  expect_check_refused(scene, markers_, workcell_, expected);
}

TEST_F(CheckCommand, ASceneWithObjectForObjectsIsRefusedAtItsLine) {
  const std::string text = read_file(scene_);
  const auto scene = write("object.yaml", replaced(text, "\nobjects:", "\nobject:"));
  const std::string expected = fmt::format("{}:{}: unknown key 'object' (did you mean 'objects'?)", scene.string(),
                                           line_holding(text, "objects:"));
  expect_run_refused(scene, markers_, workcell_, expected);
  expect_check_refused(scene, markers_, workcell_, expected);
}

TEST_F(CheckCommand, AMarkerMapNamingCupOneIsRefusedNamingTheElementItMissed) {
  const std::string text = read_file(markers_);
  const auto markers = write("cup_one.yaml", replaced(text, "element: cup_1", "element: cup_one"));
  const std::string expected =
      fmt::format("{}:{}: marker element 'cup_one' is not an element of {}, whose 'cup_1' ({}:{}) has no marker",
                  markers.string(), line_holding(text, "element: cup_1"), scene_.string(), scene_.string(),
                  line_holding(read_file(scene_), "{name: cup_1,"));
  expect_run_refused(scene_, markers, workcell_, expected);
  expect_check_refused(scene_, markers, workcell_, expected);
}

TEST_F(CheckCommand, AWorkcellObjectBeyondReachIsRefusedWithItsDistance) {
  // No table, so that only the reach is at fault: cup_1 3 m along the table's y from the base.
  const auto workcell = write("far.yaml",
                              "robot_base: {position: [0.6, -0.1, 0.0], yaw_deg: 90}\n"
                              "objects:\n"
                              "  - {name: tray, position: [0.6, 0.5]}\n"
                              "  - {name: cup_1, position: [0.6, 2.9], size: [0.065, 0.065, 0.1]}\n");
  const std::string expected = workcell.string() +
                               ":4: workcell object 'cup_1' is 3.00 m from the robot's base, beyond the Panda's "
                               "reach of 1.28 m";
  expect_run_refused(scene_, markers_, workcell, expected);
  expect_check_refused(scene_, markers_, workcell, expected);
}

TEST_F(CheckCommand, RunWithAllowPartialGoesOnNamingTheMismatch) {
  const std::string text = read_file(markers_);
  const auto markers = write("cup_one.yaml", replaced(text, "element: cup_1", "element: cup_one"));
  const fs::path out = directory_ / "out";
  const CommandResult result =
      run_command(SHOWME_BINARY,
                  {"run", "--video", (kDemonstration / "video.mp4").string(), "--calib",
                   (kDemonstration / "video_calibration.yaml").string(), "--markers", markers.string(), "--scene",
                   scene_.string(), "--workcell", workcell_.string(), "--out", out.string(), "--allow-partial"},
                  kTimeout);
  EXPECT_NE(result.standard_error.find(fmt::format("going on with --allow-partial: {}:{}:", markers.string(),
                                                   line_holding(text, "element: cup_1"))),
            std::string::npos)
      << result.standard_error;
  // cup_1 was never perceived: named on the summary line and in the report.
  EXPECT_NE(result.standard_output.find("; never seen in the video: cup_1\n"), std::string::npos)
      << result.standard_output;
  EXPECT_NE(read_file(out / "report.html").find("Never seen in the demonstration: cup_1."), std::string::npos);
}

}  // namespace
}  // namespace showme
