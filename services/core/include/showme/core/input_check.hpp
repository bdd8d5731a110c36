// Whether the inputs of one job belong together, checked before any work (`showme check`, and the
// start of `showme run`): every scene element has a marker and every marker an element, every
// workcell object is known, on the table and within the robot's reach, the camera calibration is
// for the video's frames, and every output directory can be written. Reading the files is the
// caller's (each with its strict reader); this compares what they hold, and writes nothing.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/core/workcell.hpp"
#include "showme/core/yaml_reader.hpp"

namespace showme {

struct InputFinding {
  bool mismatch{false};
  std::string text;  // one line; "<file>:<line>: ..." where there is a line to name
};

struct CheckedMarkers {
  std::vector<std::string> elements;  // the element of every marker, in file order
  SourceLines lines;                  // of each element's first marker (read_marker_map)
};

struct CheckedWorkcell {
  Workcell cell;
  SourceLines lines;  // of each object (read_workcell)
};

struct CheckedCamera {
  std::string calibration;  // its path, for messages
  std::array<int, 2> calibration_size{};
  std::string video;
  std::array<int, 2> video_size{};
};

struct InputCheckInputs {
  SceneDescription scene;
  SourceLines scene_lines;  // read_scene_description's
  std::optional<CheckedMarkers> markers;
  std::optional<CheckedWorkcell> workcell;
  double robot_reach_m{0.0};  // how far the robot's tip gets from its base (planner::RobotModel::tip_reach)
  std::string robot_name{"the Panda"};
  std::optional<CheckedCamera> camera;
  std::vector<std::filesystem::path> output_directories;  // to be written; need not exist yet
};

struct InputCheck {
  std::vector<InputFinding> findings;  // in the order of the checks, passes included

  [[nodiscard]] std::size_t mismatches() const;
  // nullptr when every check passed.
  [[nodiscard]] const InputFinding* first_mismatch() const;
  // "N checks: all passed" or "N checks: M mismatches".
  [[nodiscard]] std::string summary() const;
};

// How far a workcell object's centre may sit outside the table's rectangle, or below its top (m).
inline constexpr double kOnTableTolerance = 0.005;

// Runs every check the inputs allow. A marker naming no scene element is paired, in one finding,
// with the unmarked scene element nearest to it by name (the likely typo); every other unmarked
// element or unknown marker element is a finding of its own. Throws nothing for a mismatch.
[[nodiscard]] InputCheck check_inputs(const InputCheckInputs& inputs);

// Whether `directory` could be written by this process: it is a writable directory, or the
// nearest existing ancestor is. Creates nothing. The problem, or nullopt.
[[nodiscard]] std::optional<std::string> directory_write_problem(const std::filesystem::path& directory);

// The scene's hands and objects that appear in no sample of `stream`, in scene order.
[[nodiscard]] std::vector<std::string> elements_never_seen(const SceneDescription& scene, const PoseStream& stream);

}  // namespace showme
