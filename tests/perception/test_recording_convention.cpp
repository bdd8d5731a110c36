// The recording convention of docs/recording.md, end to end with the real binary: a generated
// demonstration filmed with its markers where `showme markers` says to tape them (the printed map,
// only its table reference moved into view, as the docs allow), perceived and replicated by
// `showme run` in a workcell. Every frame — the generator's, the map's, perception's and the
// replica's — must be the one object frame of docs/formats.md for the placements to come out right.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "command_runner.hpp"
#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/perception/marker_map.hpp"
#include "showme/video_synthesis/demonstration_renderer.hpp"
#include "showme/video_synthesis/scene_framing.hpp"
#include "temporary_directory.hpp"

namespace showme {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;

constexpr std::chrono::seconds kTimeout{120};
const fs::path kWorkcell = fs::path(SHOWME_EXAMPLES_DIR) / "cups_on_tray" / "workcells" / "tray_moved.yaml";

CommandResult showme(const std::vector<std::string>& arguments) {
  return testing::run_command(SHOWME_BINARY, arguments, kTimeout);
}

// The first perceived row of `element` in a pose stream.
Pose first_pose_of(const PoseStream& stream, const std::string& element) {
  for (const auto& sample : stream.samples) {
    if (sample.element == element) return sample.pose;
  }
  ADD_FAILURE() << element << " was never perceived";
  return {};
}

Pose last_pose_of(const PoseStream& stream, const std::string& element) {
  for (auto sample = stream.samples.rbegin(); sample != stream.samples.rend(); ++sample) {
    if (sample->element == element) return sample->pose;
  }
  ADD_FAILURE() << element << " is not in the stream";
  return {};
}

TEST(RecordingConvention, ADemonstrationTapedAsDocumentedReplicatesWithinOneCentimetreAndFiveDegrees) {
  const testing::TemporaryDirectory temporary("showme-recording-convention");
  const fs::path& directory = temporary.path();
  const fs::path demo = directory / "demo";
  const fs::path print = directory / "print";

  // The demonstration, and the markers printed for its scene.
  const CommandResult generated = showme({"generate", "--task", "cups_on_tray", "--subject", "1", "--repetition", "1",
                                          "--seed", "1041", "--out", demo.string()});
  ASSERT_EQ(generated.exit_status, 0) << generated.standard_error;
  const CommandResult printed = showme({"markers", "--scene", (demo / "scene.yaml").string(), "--out", print.string()});
  ASSERT_EQ(printed.exit_status, 0) << printed.standard_error;
  EXPECT_NE(printed.standard_output.find(perception::kObjectFrameNote), std::string::npos) << printed.standard_output;

  const SceneDescription scene = read_scene_description(demo / "scene.yaml");
  perception::MarkerMap map = perception::read_marker_map(print / "markers.yaml");
  // The documented rule: one marker at the centre of a cup's top face, half its height above its
  // box centre.
  for (const char* cup : {"cup_1", "cup_2"}) {
    const auto markers = map.markers_of(cup);
    ASSERT_EQ(markers.size(), 1U) << cup;
    EXPECT_EQ(markers[0].element_from_marker.position, Eigen::Vector3d(0.0, 0.0, 0.05)) << cup;
  }

  // Filmed from above with the table reference in view: the one edit recording.md allows.
  const PoseStream truth = read_pose_stream(demo / "poses.csv");
  video_synthesis::RenderOptions options;
  options.effects.seed = 1041;
  video_synthesis::frame_camera_over(truth, scene, options);
  map.table_reference->table_from_marker = options.marker_map->table_reference->table_from_marker;
  perception::write_marker_map(map, print / "markers.yaml");
  options.marker_map = map;
  const auto video = video_synthesis::render_video(truth, scene, options, directory / "video.mp4");

  const fs::path out = directory / "out";
  const CommandResult run =
      showme({"run", "--video", video.video.string(), "--calib", video.calibration.string(), "--markers",
              (print / "markers.yaml").string(), "--scene", (demo / "scene.yaml").string(), "--workcell",
              kWorkcell.string(), "--out", out.string()});
  ASSERT_EQ(run.exit_status, 0) << run.standard_output << run.standard_error;

  // Perception gives the box centre: a cup resting on the table at z = h / 2.
  const PoseStream perceived = read_pose_stream(out / "poses.csv");
  for (const char* cup : {"cup_1", "cup_2"}) {
    const Pose seen = first_pose_of(perceived, cup);
    const Pose real = first_pose_of(truth, cup);
    EXPECT_NEAR(real.position.z(), 0.05, 1e-9) << cup;
    EXPECT_LT((seen.position - real.position).norm(), 0.01) << cup;
  }

  std::ifstream input(out / "replica.json");
  const auto record = nlohmann::json::parse(input);
  EXPECT_TRUE(record["succeeded"].get<bool>()) << record["failure"].dump();
  ASSERT_EQ(record["placements"].size(), 2U) << record["placements"].dump();
  for (const auto& placement : record["placements"]) {
    EXPECT_EQ(placement["target"], "tray");
    // What the replica aimed at is where the cup really ended on the tray, in the tray's frame.
    const std::string cup = placement["object"].get<std::string>();
    const Eigen::Vector3d put = last_pose_of(truth, "tray").to_isometry().inverse() * last_pose_of(truth, cup).position;
    const auto& demonstrated = placement["demonstrated"]["position"];
    const Eigen::Vector3d aimed(demonstrated[0].get<double>(), demonstrated[1].get<double>(),
                                demonstrated[2].get<double>());
    EXPECT_LT((aimed - put).norm(), 0.01)
        << cup << " demonstrated at " << aimed.transpose() << ", put at " << put.transpose();
    ASSERT_TRUE(placement["position_error_m"].is_number()) << placement.dump();
    EXPECT_LT(placement["position_error_m"].get<double>(), 0.01) << placement.dump();
    EXPECT_LT(placement["angle_error_deg"].get<double>(), 5.0) << placement.dump();
    std::cout << cup << " on the tray: perceived " << 1000.0 * (aimed - put).norm() << " mm from the truth; replica "
              << 1000.0 * placement["position_error_m"].get<double>() << " mm, "
              << placement["angle_error_deg"].get<double>() << " deg from the perceived\n";
  }
}

}  // namespace
}  // namespace showme
