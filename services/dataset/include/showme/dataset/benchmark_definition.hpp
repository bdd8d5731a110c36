// A benchmark: a named, fixed list of demonstrations (task, subject, repetition, seed, and
// optionally noise), read from YAML such as examples/benchmark/paper_250.yaml.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "showme/dataset/demonstration_generator.hpp"

namespace showme::dataset {

struct BenchmarkDefinition {
  std::string name;
  std::vector<DemonstrationSpec> demonstrations;
};

// YAML: `name: ...` and `demonstrations: [{task: NAME, subject: N, repetition: R, seed: S,
// noise: SIGMA, dropout: RATE}, ...]` (noise and dropout optional, 0 by default). Throws
// InvalidInputError "<path>:<line>: <problem>" for a bad entry or two entries alike (same
// id, noise and dropout).
[[nodiscard]] BenchmarkDefinition read_benchmark_definition(const std::filesystem::path& path);
[[nodiscard]] BenchmarkDefinition parse_benchmark_definition(const std::string& yaml_text,
                                                             const std::string& source_name);

}  // namespace showme::dataset
