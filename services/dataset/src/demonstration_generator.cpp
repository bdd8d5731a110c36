#include "showme/dataset/demonstration_generator.hpp"

#include <fmt/format.h>

#include <cmath>

#include "showme/core/error.hpp"
#include "showme/dataset/sensor_noise.hpp"
#include "task_scripts.hpp"

namespace showme::dataset {

std::string demonstration_id(const DemonstrationSpec& spec) {
  const auto& info = task_info(spec.task);
  return fmt::format("{}_{}_s{:02}_r{}", context_name(info.context), info.name, spec.subject, spec.repetition);
}

Demonstration generate_demonstration(const DemonstrationSpec& spec) {
  if (spec.subject < 1) throw InvalidInputError(fmt::format("subject {} must be 1 or more", spec.subject));
  if (spec.repetition < 1) throw InvalidInputError(fmt::format("repetition {} must be 1 or more", spec.repetition));
  if (!std::isfinite(spec.noise_sigma_m) || spec.noise_sigma_m < 0.0) {
    throw InvalidInputError(
        fmt::format("noise sigma {} must be a finite number of metres, 0 or more", spec.noise_sigma_m));
  }
  if (!(spec.dropout_rate >= 0.0 && spec.dropout_rate < 1.0)) {
    throw InvalidInputError(fmt::format("dropout rate {} must be in [0, 1)", spec.dropout_rate));
  }
  auto performed = perform_task(spec.task, spec.subject, spec.repetition, spec.seed);
  Demonstration demonstration;
  demonstration.spec = spec;
  demonstration.id = demonstration_id(spec);
  demonstration.poses = apply_sensor_noise(performed.poses, {spec.noise_sigma_m, spec.dropout_rate, spec.seed});
  demonstration.scene = std::move(performed.scene);
  demonstration.ground_truth = std::move(performed.ground_truth);
  demonstration.ground_truth.demonstration = demonstration.id;
  demonstration.distractors = std::move(performed.distractors);
  demonstration.pass_bys = std::move(performed.pass_bys);
  return demonstration;
}

}  // namespace showme::dataset
