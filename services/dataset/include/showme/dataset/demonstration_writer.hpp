// A generated demonstration on disk, as `showme analyze` and `showme eval` read it: poses.csv
// (pose stream), scene.yaml (scene file, both docs/formats.md), ground_truth.json (segmentation.json schema).
#pragma once

#include <filesystem>
#include <string>

#include "showme/dataset/demonstration_generator.hpp"

namespace showme::dataset {

// The scene file: hands and objects with their sizes, and comment lines naming the demonstration,
// its distractors and its pass-bys for a person reading it.
[[nodiscard]] std::string scene_yaml(const Demonstration& demonstration);

// Creates `directory` if needed and writes the three files into it, each complete or not at all.
// Throws showme::Error when a file cannot be written.
void write_demonstration(const Demonstration& demonstration, const std::filesystem::path& directory);

}  // namespace showme::dataset
