#include "showme/dataset/demonstration_writer.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <system_error>

#include "showme/core/error.hpp"
#include "showme/core/segmentation_json.hpp"

namespace showme::dataset {
namespace {

// Written beside its final name and renamed over it: a reader never sees half a file.
void write_file(const std::filesystem::path& path, const std::string& contents) {
  const auto staging = path.parent_path() / fmt::format(".{}.partial-{}", path.filename().string(), getpid());
  {
    std::ofstream output(staging, std::ios::binary);
    output << contents;
    output.flush();
    if (!output) {
      std::error_code ignored;
      std::filesystem::remove(staging, ignored);
      throw Error(fmt::format("{}: cannot write", path.string()));
    }
  }
  std::error_code error;
  std::filesystem::rename(staging, path, error);
  if (error) {
    std::filesystem::remove(staging, error);
    throw Error(fmt::format("{}: cannot write: {}", path.string(), error.message()));
  }
}

}  // namespace

std::string scene_yaml(const Demonstration& demonstration) {
  const auto& spec = demonstration.spec;
  const auto& info = task_info(spec.task);
  std::string text = fmt::format("# showme generated demonstration {}: {} task {}, {}\n", demonstration.id,
                                 context_name(info.context), info.number, info.description);
  text += fmt::format("# subject {}, repetition {}, seed {}, noise sigma {} m, dropout rate {}\n", spec.subject,
                      spec.repetition, spec.seed, spec.noise_sigma_m, spec.dropout_rate);
  text +=
      "# table frame: x to the subject's right, y away, z up from the table top; an object's pose is its box\n"
      "# centre, so one resting on the table has z = dz / 2\n";
  if (!demonstration.distractors.empty()) {
    text += fmt::format("# distractors, never touched: {}\n", fmt::join(demonstration.distractors, ", "));
  }
  for (const auto& pass : demonstration.pass_bys) {
    text += fmt::format("# pass-by: {} passes {} at {:.3f} m, {:.2f} m/s, frame {}\n", pass.carried, pass.passed,
                        pass.closest_distance_m, pass.speed_mps, pass.frame);
  }
  text += fmt::format("hands: [{}]\nobjects:\n", fmt::join(demonstration.scene.hands, ", "));
  for (const auto& object : demonstration.scene.objects) {
    if (object.size) {
      text += fmt::format("  - {{name: {}, size: [{}, {}, {}]}}\n", object.name, (*object.size)[0], (*object.size)[1],
                          (*object.size)[2]);
    } else {
      text += fmt::format("  - {{name: {}}}\n", object.name);
    }
  }
  return text;
}

void write_demonstration(const Demonstration& demonstration, const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw Error(fmt::format("{}: cannot create the directory: {}", directory.string(), error.message()));
  std::ostringstream poses;
  write_pose_stream(poses, demonstration.poses);
  write_file(directory / "poses.csv", poses.str());
  write_file(directory / "scene.yaml", scene_yaml(demonstration));
  write_file(directory / "ground_truth.json", segmentation_json(demonstration.ground_truth).dump(2) + "\n");
}

}  // namespace showme::dataset
