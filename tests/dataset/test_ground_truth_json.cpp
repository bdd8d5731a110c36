// ground_truth.json in the segmentation.json schema: written and read back unchanged, and the
// analysis's own segmentation.json (units, extra keys) read by the same reader.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>

#include "showme/core/error.hpp"
#include "showme/core/segmentation_json.hpp"
#include "showme/dataset/demonstration_generator.hpp"
#include "showme/dataset/demonstration_writer.hpp"

namespace showme::dataset {
namespace {

std::filesystem::path temporary_directory(const std::string& name) {
  const auto directory = std::filesystem::temp_directory_path() / fmt::format("showme_test_gt_{}_{}", name, ::getpid());
  std::filesystem::remove_all(directory);
  return directory;
}

TEST(GroundTruthJson, WrittenDemonstrationReadsBackUnchanged) {
  for (const auto task : {Task::kToast, Task::kWeighAndBox}) {
    const auto demonstration = generate_demonstration({task, 2, 1, 77});
    const auto directory = temporary_directory(std::string(task_info(task).name));
    write_demonstration(demonstration, directory);
    const auto read = read_segmentation_json(directory / "ground_truth.json");
    EXPECT_EQ(read, demonstration.ground_truth);
    EXPECT_EQ(read_scene_description(directory / "scene.yaml"), demonstration.scene);
    // The reader normalizes quaternions, which may move their last bit.
    const auto poses = read_pose_stream(directory / "poses.csv");
    ASSERT_EQ(poses.samples.size(), demonstration.poses.samples.size());
    for (std::size_t i = 0; i < poses.samples.size(); ++i) {
      const auto& read_back = poses.samples[i];
      const auto& written = demonstration.poses.samples[i];
      ASSERT_EQ(read_back.frame, written.frame);
      ASSERT_EQ(read_back.time_s, written.time_s);
      ASSERT_EQ(read_back.element, written.element);
      ASSERT_EQ(read_back.pose.position, written.pose.position);
      ASSERT_TRUE(read_back.pose.orientation.coeffs().isApprox(written.pose.orientation.coeffs(), 1e-15));
    }
    std::filesystem::remove_all(directory);
  }
}

TEST(GroundTruthJson, HasTheSegmentationSchema) {
  const auto demonstration = generate_demonstration({Task::kMoveCup, 1, 1, 5});
  const auto json = segmentation_json(demonstration.ground_truth);
  EXPECT_EQ(json.at("fps").get<double>(), 30.0);
  EXPECT_EQ(json.at("frames").get<std::uint64_t>(), demonstration.ground_truth.frames);
  const auto& activity = json.at("activities").at(0);
  for (const char* key : {"start_frame", "end_frame", "hand", "object", "units", "primitives"}) {
    EXPECT_TRUE(activity.contains(key)) << key;
  }
  EXPECT_TRUE(activity.at("units").empty());
  EXPECT_EQ(activity.at("primitives").at(0).at("type"), "move_to");
  EXPECT_EQ(activity.at("primitives").at(0).at("target"), "cup");
  EXPECT_FALSE(activity.at("primitives").at(0).contains("object"));
}

TEST(GroundTruthJson, ReadsTheAnalysisOutputWithUnitsAndExtraKeys) {
  const std::string text = R"({"fps": 30.0, "frames": 300, "activities": [{"start_frame": 20, "end_frame": 200,
    "hand": "right_hand", "object": "cup", "units": [
      {"start_frame": 20, "end_frame": 120, "kind": "HO", "object": "cup", "unity": [], "background": null, "oo": null, "complexity": false},
      {"start_frame": 121, "end_frame": 200, "kind": "HOO", "object": "cup", "unity": ["cup", "saucer"], "background": "tray",
       "oo": "significant", "complexity": true}],
    "primitives": [{"type": "move_to", "target": "cup", "relative_pose": {"position": [0, 0, 0.1], "orientation": [0, 0, 0, 1]}},
      {"type": "grasp", "object": "cup"}, {"type": "move_to", "object": "cup", "target": "tray"},
      {"type": "move_pattern", "object": "cup", "target": "tray", "pattern": [{"position": [1, 2, 3], "orientation": [0, 0, 0, 1]}]},
      {"type": "release", "object": "cup"}]}],
    "showme_version": "0.1.0", "parameters": {"window": 40}})";
  const auto segmentation = parse_segmentation_json(text, "segmentation.json");
  EXPECT_EQ(segmentation.frames, 300U);
  ASSERT_EQ(segmentation.activities.size(), 1U);
  const auto& activity = segmentation.activities[0];
  ASSERT_EQ(activity.units.size(), 2U);
  EXPECT_EQ(activity.units[1].kind, UnitKind::kHOO);
  EXPECT_EQ(activity.units[1].background, std::optional<std::string>("tray"));
  EXPECT_EQ(activity.units[1].oo, OoType::kSignificant);
  EXPECT_EQ(activity.units[1].unity, (std::vector<std::string>{"cup", "saucer"}));
  EXPECT_TRUE(activity.units[1].complexity);
  EXPECT_FALSE(activity.units[0].background.has_value());
  ASSERT_EQ(activity.primitives.size(), 5U);
  EXPECT_EQ(activity.primitives[0].relative_pose->position.z(), 0.1);
  EXPECT_EQ(activity.primitives[2].object, "cup");
  EXPECT_EQ(activity.primitives[2].target, "tray");
  EXPECT_EQ(activity.primitives[3].type, PrimitiveType::kMovePattern);
  EXPECT_EQ(activity.primitives[3].pattern.size(), 1U);
}

void expect_error(const std::string& text, const std::string& expected) {
  try {
    (void)parse_segmentation_json(text, "s.json");
    FAIL() << "no error for " << text;
  } catch (const InvalidInputError& error) {
    EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
  }
}

TEST(GroundTruthJson, BadFilesAreNamed) {
  expect_error("{", "s.json: not JSON");
  expect_error(R"({"fps": 30, "activities": []})", "s.json: top level: missing 'frames'");
  expect_error(R"({"fps": 30, "frames": 3, "activities": [{"start_frame": 0, "end_frame": 1, "hand": "h", "object": "o",
    "primitives": [{"type": "fly"}]}]})",
               "activities[0].primitives[0]: unknown primitive type 'fly'");
  expect_error(R"({"fps": 30, "frames": -3, "activities": []})", "'frames' must be a frame number");
  EXPECT_THROW((void)read_segmentation_json("/nonexistent/segmentation.json"), InvalidInputError);
}

}  // namespace
}  // namespace showme::dataset
