#include "showme/dataset/benchmark_definition.hpp"

#include <fmt/format.h>
#include <cmath>
#include <set>
#include <tuple>

#include "showme/core/error.hpp"
#include "showme/core/text_file.hpp"
#include "showme/core/yaml_reader.hpp"

namespace showme::dataset {
namespace {

class EntryReader {
 public:
  explicit EntryReader(const YamlReader& reader) : reader_(reader) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& problem) const { reader_.fail(node, problem); }

  std::string text(const YAML::Node& entry, const char* key, const char* what) const {
    return reader_.text(reader_.require(entry, key, what), fmt::format("'{}'", key));
  }
  int integer(const YAML::Node& entry, const char* key, const char* what) const {
    return reader_.integer(reader_.require(entry, key, what), fmt::format("'{}'", key));
  }
  std::uint64_t seed(const YAML::Node& entry, const char* what) const {
    return reader_.unsigned_integer(reader_.require(entry, "seed", what), "'seed'");
  }
  double optional_number(const YAML::Node& entry, const char* key) const {
    return entry[key] ? reader_.number(entry[key], fmt::format("'{}'", key)) : 0.0;
  }

 private:
  const YamlReader& reader_;
};

}  // namespace

BenchmarkDefinition parse_benchmark_definition(const std::string& yaml_text, const std::string& source_name) {
  const YamlReader yaml(source_name);
  const YAML::Node root = yaml.load(yaml_text);
  const EntryReader reader(yaml);
  if (!root.IsMap()) yaml.fail_at_line(1, "a benchmark is a mapping with 'name' and 'demonstrations'");
  yaml.expect_keys(root, {"name", "demonstrations"});
  BenchmarkDefinition benchmark;
  benchmark.name = reader.text(root, "name", "the benchmark");
  const YAML::Node entries = root["demonstrations"];
  if (!entries || !entries.IsSequence() || entries.size() == 0) {
    yaml.fail_at_line(entries ? entries.Mark().line + 1 : 1, "the benchmark lists no demonstrations");
  }
  std::set<std::tuple<std::string, double, double>> seen;
  for (const auto& entry : entries) {
    if (!entry.IsMap()) reader.fail(entry, "a demonstration is {task: NAME, subject: N, repetition: R, seed: S}");
    yaml.expect_keys(entry, {"task", "subject", "repetition", "seed", "noise", "dropout"});
    DemonstrationSpec spec;
    const char* const what = "a demonstration";
    const auto task = reader.text(entry, "task", what);
    try {
      spec.task = task_from_name(task);
    } catch (const InvalidInputError& error) {
      reader.fail(entry["task"], error.what());
    }
    spec.subject = reader.integer(entry, "subject", what);
    spec.repetition = reader.integer(entry, "repetition", what);
    spec.seed = reader.seed(entry, what);
    spec.noise_sigma_m = reader.optional_number(entry, "noise");
    spec.dropout_rate = reader.optional_number(entry, "dropout");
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
