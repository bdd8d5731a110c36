// Whether a job's inputs belong together: markers and scene elements, workcell objects on the
// table and within reach, the camera, the output directories.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "showme/core/input_check.hpp"

namespace showme {
namespace {

namespace fs = std::filesystem;

InputCheckInputs cups_scene() {
  InputCheckInputs inputs;
  inputs.scene = parse_scene_description(
      "hands: [right_hand]\nobjects:\n  - {name: tray, size: [0.4, 0.3, 0.02]}\n"
      "  - {name: cup_1, size: [0.08, 0.08, 0.1]}\n",
      "scene.yaml", &inputs.scene_lines);
  inputs.scene_lines.source = "scene.yaml";
  inputs.robot_reach_m = 1.0;
  return inputs;
}

CheckedMarkers markers(const std::vector<std::string>& elements) {
  CheckedMarkers checked;
  checked.lines.source = "markers.yaml";
  for (std::size_t i = 0; i < elements.size(); ++i) checked.lines.lines.emplace(elements[i], static_cast<int>(i + 3));
  checked.elements = elements;
  return checked;
}

std::vector<std::string> mismatches(const InputCheck& check) {
  std::vector<std::string> texts;
  for (const auto& finding : check.findings) {
    if (finding.mismatch) texts.push_back(finding.text);
  }
  return texts;
}

TEST(InputCheck, EveryElementHasAMarkerAndEveryMarkerAnElement) {
  InputCheckInputs inputs = cups_scene();
  inputs.markers = markers({"right_hand", "tray", "tray", "cup_1"});
  const InputCheck check = check_inputs(inputs);
  EXPECT_EQ(check.mismatches(), 0U);
  ASSERT_EQ(check.findings.size(), 1U);
  EXPECT_EQ(check.findings[0].text,
            "markers.yaml: 4 markers, every one on an element of scene.yaml, every element marked");
  EXPECT_EQ(check.summary(), "1 checks: all passed");
}

TEST(InputCheck, AMisnamedMarkerIsOneFindingWithTheElementItMissed) {
  InputCheckInputs inputs = cups_scene();
  inputs.markers = markers({"right_hand", "tray", "cup_one"});
  const InputCheck check = check_inputs(inputs);
  EXPECT_EQ(mismatches(check),
            std::vector<std::string>{"markers.yaml:5: marker element 'cup_one' is not an element of scene.yaml, whose "
                                     "'cup_1' (scene.yaml:4) has no marker"});
  EXPECT_EQ(check.summary(), "1 checks: 1 mismatch");
  ASSERT_NE(check.first_mismatch(), nullptr);

  inputs.markers = markers({"right_hand", "cup_1"});
  EXPECT_EQ(mismatches(check_inputs(inputs)),
            std::vector<std::string>{"scene.yaml:3: scene element 'tray' has no marker in markers.yaml"});
  inputs.markers = markers({"right_hand", "tray", "cup_1", "bottle"});
  EXPECT_EQ(mismatches(check_inputs(inputs)),
            std::vector<std::string>{"markers.yaml:6: marker element 'bottle' is not an element of scene.yaml"});
}

TEST(InputCheck, WorkcellObjectsAreOnTheTableAndWithinReach) {
  InputCheckInputs inputs = cups_scene();
  CheckedWorkcell workcell;
  // Base at (0.6, -0.1) facing +y; cup_1 3 m away along the table's y: 3.0 m from the base.
  workcell.cell = parse_workcell(
      "robot_base: {position: [0.6, -0.1, 0.0], yaw_deg: 90}\ntable: {position: [0.6, 0.3], size: [1.1, 1.0]}\n"
      "objects:\n  - {name: tray, position: [0.6, 0.5]}\n  - {name: cup_1, position: [0.6, 2.9]}\n",
      "cell.yaml", &inputs.scene, &workcell.lines);
  workcell.lines.source = "cell.yaml";
  inputs.workcell = workcell;
  InputCheck check = check_inputs(inputs);
  ASSERT_EQ(check.findings.size(), 2U);
  EXPECT_EQ(check.findings[0].text, "cell.yaml:4: 'tray' is on the table, 0.60 m from the robot's base (reach 1.00 m)");
  EXPECT_FALSE(check.findings[0].mismatch);
  EXPECT_EQ(check.findings[1].text,
            "cell.yaml:5: workcell object 'cup_1' at (0.600, 2.900, 0.050) m is not on the table");

  inputs.workcell->cell.table.reset();  // no table: only above the table plane, and within reach
  check = check_inputs(inputs);
  EXPECT_EQ(mismatches(check), std::vector<std::string>{"cell.yaml:5: workcell object 'cup_1' is 3.00 m from the "
                                                        "robot's base, beyond the Panda's reach of 1.00 m"});
  inputs.workcell->cell.objects[1].pose.position.z() = -0.2;
  EXPECT_NE(mismatches(check_inputs(inputs)).at(0).find("is not on the table"), std::string::npos);
}

TEST(InputCheck, TheCalibrationIsForTheVideosFrames) {
  InputCheckInputs inputs = cups_scene();
  inputs.camera = CheckedCamera{"cam.yaml", {1280, 720}, "video.mp4", {640, 480}};
  EXPECT_EQ(mismatches(check_inputs(inputs)),
            std::vector<std::string>{"video.mp4: frames are 640x480 pixels, the calibration cam.yaml is for 1280x720"});
  inputs.camera->video_size = {1280, 720};
  EXPECT_EQ(check_inputs(inputs).mismatches(), 0U);
}

TEST(InputCheck, OutputDirectoriesMustBeWritableAndAreNotCreated) {
  const fs::path root = fs::temp_directory_path() / ("showme_input_check_" + std::to_string(::getpid()));
  fs::create_directories(root);
  EXPECT_EQ(directory_write_problem(root / "new" / "deeper"), std::nullopt);
  EXPECT_FALSE(fs::exists(root / "new")) << "nothing created";
  std::ofstream(root / "file") << "x";
  EXPECT_EQ(directory_write_problem(root / "file" / "out"), (root / "file").string() + " is not a directory");
  InputCheckInputs inputs = cups_scene();
  inputs.output_directories = {root / "out", root / "file" / "out"};
  EXPECT_EQ(mismatches(check_inputs(inputs)),
            std::vector<std::string>{(root / "file" / "out").string() +
                                     ": cannot be written: " + (root / "file").string() + " is not a directory"});
  fs::remove_all(root);
}

TEST(InputCheck, ElementsNeverSeenAreNamedInSceneOrder) {
  const InputCheckInputs inputs = cups_scene();
  PoseStream stream;
  stream.samples.push_back({0, 0.0, "cup_1", Pose{}, 0});
  stream.samples.push_back({1, 0.033, "cup_1", Pose{}, 0});
  EXPECT_EQ(elements_never_seen(inputs.scene, stream), (std::vector<std::string>{"right_hand", "tray"}));
}

}  // namespace
}  // namespace showme
