// `showme generate`: synthetic demonstrations with their ground truth, one or a whole benchmark.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "showme/core/error.hpp"
#include "showme/dataset/benchmark_definition.hpp"
#include "showme/dataset/demonstration_generator.hpp"
#include "showme/dataset/demonstration_writer.hpp"
#include "showme/video_synthesis/demonstration_renderer.hpp"
#include "showme/video_synthesis/scene_framing.hpp"

namespace showme::cli {
namespace {

struct GenerateOptions {
  std::string task;
  int subject{0};
  int repetition{0};
  std::optional<std::uint64_t> seed;
  std::string benchmark;
  std::optional<double> noise;
  std::optional<double> dropout;
  std::string out;
  bool video{false};
};

// The camera films what the person did, not the tracker's noise: the video comes from the
// noise-free stream of the same demonstration; its image noise is the renderer's own.
void render_demonstration_video(const dataset::Demonstration& demonstration, const std::filesystem::path& directory) {
  dataset::DemonstrationSpec clean = demonstration.spec;
  clean.noise_sigma_m = 0.0;
  clean.dropout_rate = 0.0;
  const auto filmed = dataset::generate_demonstration(clean);
  video_synthesis::RenderOptions options;
  options.effects.seed = demonstration.spec.seed;
  video_synthesis::frame_camera_over(filmed.poses, filmed.scene, options);
  const auto written = video_synthesis::render_video(filmed.poses, filmed.scene, options, directory / "video.mp4");
  spdlog::info("{}: {} frames rendered to {}", demonstration.id, written.frames, written.video.string());
}

void report(const dataset::Demonstration& demonstration, const std::filesystem::path& directory) {
  fmt::print("{}: {} frames, {} activities, {} pass-bys -> {}\n", demonstration.id, demonstration.ground_truth.frames,
             demonstration.ground_truth.activities.size(), demonstration.pass_bys.size(), directory.string());
}

int run_generate(const GenerateOptions& options) {
  const std::filesystem::path out(options.out);
  if (!options.benchmark.empty()) {
    if (!options.task.empty() || options.subject != 0 || options.repetition != 0 || options.seed) {
      throw InvalidInputError(
          "--benchmark lists its demonstrations: give it without --task, --subject, --repetition, --seed");
    }
    const auto benchmark = dataset::read_benchmark_definition(options.benchmark);
    for (auto spec : benchmark.demonstrations) {
      // The command line's noise applies to every demonstration of the benchmark.
      if (options.noise) spec.noise_sigma_m = *options.noise;
      if (options.dropout) spec.dropout_rate = *options.dropout;
      const auto demonstration = dataset::generate_demonstration(spec);
      const auto directory = out / demonstration.id;
      dataset::write_demonstration(demonstration, directory);
      if (options.video) render_demonstration_video(demonstration, directory);
      spdlog::debug("{}: written to {}", demonstration.id, directory.string());
    }
    fmt::print("{}: {} demonstrations in {}\n", benchmark.name, benchmark.demonstrations.size(), out.string());
    return EXIT_SUCCESS;
  }
  if (options.task.empty() || options.subject == 0 || options.repetition == 0 || !options.seed) {
    throw InvalidInputError(
        "give --task, --subject, --repetition and --seed for one demonstration, or --benchmark FILE");
  }
  dataset::DemonstrationSpec spec;
  spec.task = dataset::task_from_name(options.task);
  spec.subject = options.subject;
  spec.repetition = options.repetition;
  spec.seed = *options.seed;
  spec.noise_sigma_m = options.noise.value_or(0.0);
  spec.dropout_rate = options.dropout.value_or(0.0);
  const auto demonstration = dataset::generate_demonstration(spec);
  dataset::write_demonstration(demonstration, out);
  if (options.video) render_demonstration_video(demonstration, out);
  report(demonstration, out);
  return EXIT_SUCCESS;
}

}  // namespace

void add_generate_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<GenerateOptions>();
  CLI::App* command = app.add_subcommand(
      "generate", "Write synthetic demonstrations (poses.csv, scene.yaml, ground_truth.json) of the paper's tasks");
  command->add_option("--task", options->task, "Task name (move_cup, toast, ..., polish_stone)");
  command->add_option("--subject", options->subject, "Simulated subject, 1 or more (habits follow from it)")
      ->check(CLI::PositiveNumber);
  command->add_option("--repetition", options->repetition, "Repetition number, 1 or more")->check(CLI::PositiveNumber);
  command->add_option("--seed", options->seed, "Seed of the repetition's layout and timing");
  command->add_option("--benchmark", options->benchmark, "Benchmark YAML: generate every demonstration it lists")
      ->check(CLI::ExistingFile);
  command->add_option("--noise", options->noise,
                      "Gaussian position noise sigma in metres (paper: 0, 0.01, 0.03, 0.05)");
  command->add_option("--dropout", options->dropout, "Fraction of pose rows lost, singly and in bursts, in [0, 1)");
  command->add_flag("--video", options->video,
                    "Also render video.mp4 (1280x720, 30 fps, ArUco markers) with its calibration and marker map");
  command->add_option("--out", options->out, "Output directory (one subdirectory per demonstration with --benchmark)")
      ->required();
  command->callback([&action, options] { action = [options] { return run_generate(*options); }; });
}

}  // namespace showme::cli
