// The ten task scripts: how the experimenter sets the table for a task and how a subject with
// given habits performs it, with the ground truth written as each action is taken.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "showme/dataset/demonstration_generator.hpp"

namespace showme::dataset {

// The noise-free demonstration: every element detected in every frame.
struct PerformedTask {
  PoseStream poses;
  SceneDescription scene;
  Segmentation ground_truth;
  std::vector<std::string> distractors;
  std::vector<PassBy> pass_bys;
};

inline constexpr double kFramesPerSecond = 30.0;

[[nodiscard]] PerformedTask perform_task(Task task, int subject, int repetition, std::uint64_t seed);

}  // namespace showme::dataset
