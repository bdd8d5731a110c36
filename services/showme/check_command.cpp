// `showme check`: whether a scene, a marker map, a workcell (and a calibration, a video, an
// output directory) belong together, before a recording is perceived or a replica is run. The
// same checks open `showme run`. The checks are showme::check_inputs; this reads the files.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <memory>

#include "commands.hpp"
#include "showme/core/error.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/core/workcell.hpp"
#include "showme/perception/camera_calibration.hpp"
#include "showme/perception/marker_map.hpp"
#include "showme/perception/video_source.hpp"
#include "showme/planner/robot_model.hpp"

namespace showme::cli {

InputCheck check_job_inputs(const JobInputs& job) {
  InputCheckInputs inputs;
  inputs.scene = read_scene_description(job.scene, &inputs.scene_lines);
  if (!job.markers.empty()) {
    CheckedMarkers markers;
    const auto map = perception::read_marker_map(job.markers, &markers.lines);
    for (const auto& marker : map.markers) markers.elements.push_back(marker.element);
    inputs.markers = std::move(markers);
  }
  if (!job.workcell.empty()) {
    CheckedWorkcell workcell;
    workcell.cell = read_workcell(job.workcell, &inputs.scene, &workcell.lines);
    inputs.workcell = std::move(workcell);
    inputs.robot_reach_m = planner::RobotModel::panda().tip_reach();
  }
  if (!job.calibration.empty()) {
    const auto calibration = perception::read_camera_calibration(job.calibration);
    if (!job.video.empty()) {
      const auto frame = perception::VideoSource::open_file(job.video).frame_size();
      inputs.camera = CheckedCamera{job.calibration,
                                    {calibration.image_size.width, calibration.image_size.height},
                                    job.video,
                                    {frame.width, frame.height}};
    }
  }
  inputs.output_directories = job.output_directories;
  return check_inputs(inputs);
}

void require_consistent_inputs(const InputCheck& check, bool allow_partial, const std::string& command) {
  const InputFinding* first = check.first_mismatch();
  if (first == nullptr) return;
  if (!allow_partial) {
    const std::size_t more = check.mismatches() - 1;
    throw InvalidInputError(more == 0 ? first->text
                                      : fmt::format("{} (and {} more: see `showme check`)", first->text, more));
  }
  for (const auto& finding : check.findings) {
    if (finding.mismatch) fmt::print(stderr, "showme {}: going on with --allow-partial: {}\n", command, finding.text);
  }
}

namespace {

struct CheckOptions {
  JobInputs job;
  std::string out;
};

int check_main(const CheckOptions& options) {
  JobInputs job = options.job;
  if (!options.out.empty()) job.output_directories.emplace_back(options.out);
  const InputCheck check = check_job_inputs(job);
  for (const auto& finding : check.findings)
    fmt::print("{} {}\n", finding.mismatch ? "mismatch:" : "ok:", finding.text);
  fmt::print("check: {}\n", check.summary());
  return check.mismatches() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

}  // namespace

void add_check_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* command = app.add_subcommand(
      "check",
      "Whether the inputs of a run belong together: every scene element has a marker and every marker an element, "
      "every workcell object is known, on the table and within the Panda's reach, the calibration fits the video, "
      "the output directory can be written. One line per finding, then a summary; exit 1 on a mismatch");
  command->add_option("--scene", options->job.scene, "Scene YAML (hands, objects)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--markers", options->job.markers, "Marker map YAML")->check(CLI::ExistingFile);
  command->add_option("--workcell", options->job.workcell, "Workcell YAML")->check(CLI::ExistingFile);
  command->add_option("--calib", options->job.calibration, "Camera calibration YAML")->check(CLI::ExistingFile);
  command->add_option("--video", options->job.video, "Demonstration video (its frame size against --calib)")
      ->check(CLI::ExistingFile);
  command->add_option("--out", options->out,
                      "An output directory to be written (run's --out); need not exist (default: none checked)");
  command->callback([&action, options] { action = [options] { return check_main(*options); }; });
}

}  // namespace showme::cli
