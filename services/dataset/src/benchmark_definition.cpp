#include "showme/dataset/benchmark_definition.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <tuple>

#include "showme/core/error.hpp"
#include "showme/core/text_file.hpp"

namespace showme::dataset {
namespace {

class EntryReader {
 public:
  explicit EntryReader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& problem) const {
    throw InvalidInputError(fmt::format("{}:{}: {}", source_, node.Mark().line + 1, problem));
  }

  template <typename T>
  T value(const YAML::Node& entry, const char* key, const char* what) const {
    const YAML::Node node = entry[key];
    if (!node) fail(entry, fmt::format("a demonstration needs '{}'", key));
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, fmt::format("'{}' must be {}, not '{}'", key, what, node.Scalar()));
    }
  }

  template <typename T>
  T optional(const YAML::Node& entry, const char* key, const char* what, T fallback) const {
    return entry[key] ? value<T>(entry, key, what) : fallback;
  }

 private:
  const std::string& source_;
};

}  // namespace

BenchmarkDefinition parse_benchmark_definition(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& error) {
    throw InvalidInputError(fmt::format("{}:{}: {}", source_name, error.mark.line + 1, error.msg));
  }
  const EntryReader reader(source_name);
  if (!root.IsMap())
    throw InvalidInputError(
        fmt::format("{}:1: a benchmark is a mapping with 'name' and 'demonstrations'", source_name));
  BenchmarkDefinition benchmark;
  benchmark.name = reader.value<std::string>(root, "name", "a string");
  const YAML::Node entries = root["demonstrations"];
  if (!entries || !entries.IsSequence() || entries.size() == 0) {
    throw InvalidInputError(fmt::format("{}:{}: the benchmark lists no demonstrations", source_name,
                                        entries ? entries.Mark().line + 1 : 1));
  }
  std::set<std::tuple<std::string, double, double>> seen;
  for (const auto& entry : entries) {
    if (!entry.IsMap()) reader.fail(entry, "a demonstration is {task: NAME, subject: N, repetition: R, seed: S}");
    DemonstrationSpec spec;
    const auto task = reader.value<std::string>(entry, "task", "a task name");
    try {
      spec.task = task_from_name(task);
    } catch (const InvalidInputError& error) {
      reader.fail(entry["task"], error.what());
    }
    spec.subject = reader.value<int>(entry, "subject", "a whole number");
    spec.repetition = reader.value<int>(entry, "repetition", "a whole number");
    spec.seed = reader.value<std::uint64_t>(entry, "seed", "a whole number, 0 or more");
    spec.noise_sigma_m = reader.optional<double>(entry, "noise", "a number of metres", 0.0);
    spec.dropout_rate = reader.optional<double>(entry, "dropout", "a number in [0, 1)", 0.0);
    if (spec.subject < 1) reader.fail(entry["subject"], "subject must be 1 or more");
    if (spec.repetition < 1) reader.fail(entry["repetition"], "repetition must be 1 or more");
    if (!std::isfinite(spec.noise_sigma_m) || spec.noise_sigma_m < 0.0)
      reader.fail(entry["noise"], "noise must be 0 or more metres");
    if (!(spec.dropout_rate >= 0.0 && spec.dropout_rate < 1.0))
      reader.fail(entry["dropout"], "dropout must be in [0, 1)");
    if (!seen.emplace(demonstration_id(spec), spec.noise_sigma_m, spec.dropout_rate).second) {
      reader.fail(entry, fmt::format("{} is listed twice", demonstration_id(spec)));
    }
    benchmark.demonstrations.push_back(spec);
  }
  return benchmark;
}

BenchmarkDefinition read_benchmark_definition(const std::filesystem::path& path) {
  return parse_benchmark_definition(read_text_file(path, "benchmark file"), path.string());
}

}  // namespace showme::dataset
