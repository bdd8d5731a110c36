// `showme run`, the README's main job: the real binary on the bundled demonstration (its video,
// and its pose stream), judged by its exit status, what it prints and the files it leaves.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "command_runner.hpp"
#include "temporary_directory.hpp"

namespace showme {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::run_command;

const fs::path kDemonstration = fs::path(SHOWME_EXAMPLES_DIR) / "cups_on_tray";
constexpr std::chrono::seconds kTimeout{300};

class RunCommand : public ::testing::Test {
 protected:
  [[nodiscard]] static CommandResult run(const std::vector<std::string>& arguments) {
    std::vector<std::string> all{"run"};
    all.insert(all.end(), arguments.begin(), arguments.end());
    return run_command(SHOWME_BINARY, all, kTimeout);
  }

  static nlohmann::json read_json(const fs::path& path) {
    std::ifstream input(path);
    return nlohmann::json::parse(input);
  }

  testing::TemporaryDirectory temporary_{"showme-run-test"};
  const fs::path& directory_ = temporary_.path();
};

TEST_F(RunCommand, ReplaysTheBundledVideoWithTheTrayMoved) {
  const fs::path out = directory_ / "out";
  const CommandResult result =
      run({"--video", (kDemonstration / "video.mp4").string(), "--calib",
           (kDemonstration / "video_calibration.yaml").string(), "--markers",
           (kDemonstration / "video_markers.yaml").string(), "--scene", (kDemonstration / "scene.yaml").string(),
           "--workcell", (kDemonstration / "workcells" / "tray_moved.yaml").string(), "--out", out.string()});
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  EXPECT_NE(result.standard_output.find("outputs in " + out.string()), std::string::npos) << result.standard_output;
  EXPECT_NE(result.standard_output.find("11 of 11 nodes succeeded"), std::string::npos) << result.standard_output;
  for (const char* file :
       {"segmentation.json", "task.xml", "scene_graphs.jsonl", "signals.csv", "poses.csv", "replica.json"}) {
    EXPECT_TRUE(fs::exists(out / file)) << file;
  }
  const auto record = read_json(out / "replica.json");
  EXPECT_TRUE(record["succeeded"].get<bool>());
  ASSERT_EQ(record["placements"].size(), 2U);
  for (const auto& placement : record["placements"]) {
    EXPECT_EQ(placement["target"], "tray");
    // Perceived from video, the demonstrated poses are a few millimetres off the real ones; the
    // replica must still reproduce them within the acceptance of the replica experiment.
    EXPECT_LT(placement["position_error_m"].get<double>(), 0.01) << placement.dump();
    EXPECT_LT(placement["yaw_error_deg"].get<double>(), 5.0) << placement.dump();
  }
  EXPECT_GT(record["simulated_time_s"].get<double>(), 5.0);
  // What the visual report draws the replica from.
  EXPECT_EQ(record["initial_object_poses"].size(), 3U);
  EXPECT_EQ(record["cell"]["objects"].size(), 3U);
  EXPECT_GT(record["paths"]["tip"].size(), 100U);
  EXPECT_GT(record["paths"]["objects"]["cup_1"].size(), 50U) << "carried";
  for (const auto& placement : record["placements"]) {
    double squared = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      const double d = placement["achieved"]["position"][axis].get<double>() -
                       placement["demonstrated"]["position"][axis].get<double>();
      squared += d * d;
    }
    EXPECT_NEAR(std::sqrt(squared), placement["position_error_m"].get<double>(), 1e-12) << placement.dump();
  }
  // The report beside the outputs, with the video's keyframes and the replica.
  std::ifstream report_file(out / "report.html");
  ASSERT_TRUE(report_file) << "report.html";
  const std::string report((std::istreambuf_iterator<char>(report_file)), std::istreambuf_iterator<char>());
  std::size_t keyframes = 0;
  for (auto at = report.find("<figure class=\"keyframe\""); at != std::string::npos;
       at = report.find("<figure class=\"keyframe\"", at + 1)) {
    ++keyframes;
  }
  EXPECT_GE(keyframes, 4U);
  EXPECT_NE(report.find("The replica succeeded"), std::string::npos);
  EXPECT_NE(report.find("<polyline data-path=\"tip\""), std::string::npos);
}

TEST_F(RunCommand, ReplaysAPoseStreamAndReportsAFailedReplica) {
  // The cups beyond the robot's reach: the plan cannot be executed, and the command says which
  // node failed, still writing the analysis and the replica record.
  const fs::path workcell = directory_ / "far.yaml";
  std::ofstream(workcell) << "robot_base: {position: [0.6, -0.1, 0.0], yaw_deg: 90}\n"
                             "objects:\n"
                             "  - {name: tray, position: [0.6, 0.5]}\n"
                             "  - {name: cup_1, position: [0.6, 1.6], size: [0.065, 0.065, 0.1]}\n"
                             "  - {name: cup_2, position: [0.3, 0.3], size: [0.065, 0.065, 0.1]}\n";
  const fs::path out = directory_ / "out";
  const CommandResult result =
      run({"--poses", (kDemonstration / "poses.csv").string(), "--scene", (kDemonstration / "scene.yaml").string(),
           "--workcell", workcell.string(), "--out", out.string()});
  EXPECT_EQ(result.exit_status, 1);
  EXPECT_NE(result.standard_error.find("showme run: the replica failed: move_to(cup_1): planning failed"),
            std::string::npos)
      << result.standard_error;
  const auto record = read_json(out / "replica.json");
  EXPECT_FALSE(record["succeeded"].get<bool>());
  EXPECT_EQ(record["nodes"][2]["name"], "move_to(cup_1)");
  EXPECT_EQ(record["nodes"][2]["state"], "failure");
  EXPECT_TRUE(fs::exists(out / "task.xml")) << "the analysis is kept";
  std::ifstream report_file(out / "report.html");
  const std::string report((std::istreambuf_iterator<char>(report_file)), std::istreambuf_iterator<char>());
  EXPECT_NE(report.find("The replica failed: move_to(cup_1): planning failed"), std::string::npos)
      << "the report has the failure";
  EXPECT_NE(report.find("No keyframes: the demonstration was given as a pose stream, not a video."), std::string::npos);
}

TEST_F(RunCommand, NamesWhatIsWrongWithItsInputs) {
  const fs::path workcell = directory_ / "bad.yaml";
  std::ofstream(workcell)
      << "robot_base: {position: [0, 0, 0]}\nobjects:\n  - {name: vase, position: [0.3, 0.2], size: [1, 1, 1]}\n";
  const CommandResult unknown =
      run({"--poses", (kDemonstration / "poses.csv").string(), "--scene", (kDemonstration / "scene.yaml").string(),
           "--workcell", workcell.string(), "--out", (directory_ / "out").string()});
  EXPECT_NE(unknown.exit_status, 0);
  EXPECT_NE(unknown.standard_error.find("object 'vase' is not an object of the scene"), std::string::npos)
      << unknown.standard_error;
  EXPECT_FALSE(fs::exists(directory_ / "out")) << "nothing written for inputs that do not read";

  const CommandResult no_calibration =
      run({"--video", (kDemonstration / "video.mp4").string(), "--markers",
           (kDemonstration / "video_markers.yaml").string(), "--scene", (kDemonstration / "scene.yaml").string(),
           "--workcell", workcell.string(), "--out", (directory_ / "out").string()});
  EXPECT_NE(no_calibration.exit_status, 0);
  EXPECT_NE(no_calibration.standard_error.find("--video needs --calib and --markers"), std::string::npos)
      << no_calibration.standard_error;
}

}  // namespace
}  // namespace showme
