// The committed benchmarks (the paper's 250-demonstration protocol, the tuning set) and the
// benchmark reader's errors.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "showme/core/error.hpp"
#include "showme/dataset/benchmark_definition.hpp"

namespace showme::dataset {
namespace {

const std::filesystem::path kBenchmarks = std::filesystem::path(SHOWME_SOURCE_DIR) / "examples" / "benchmark";

TEST(BenchmarkDefinition, Paper250FollowsThePaperProtocol) {
  const auto benchmark = read_benchmark_definition(kBenchmarks / "paper_250.yaml");
  EXPECT_EQ(benchmark.name, "paper_250");
  ASSERT_EQ(benchmark.demonstrations.size(), 250U);
  std::set<std::uint64_t> seeds;
  std::map<int, int> per_subject;
  std::set<std::string> ids;
  for (const auto& spec : benchmark.demonstrations) {
    EXPECT_EQ(task_info(spec.task).context, spec.subject <= 5 ? Context::kKitchen : Context::kWorkshop) << spec.subject;
    EXPECT_GE(spec.repetition, 1);
    EXPECT_LE(spec.repetition, 5);
    EXPECT_EQ(spec.noise_sigma_m, 0.0);
    seeds.insert(spec.seed);
    ids.insert(demonstration_id(spec));
    ++per_subject[spec.subject];
  }
  EXPECT_EQ(seeds.size(), 250U);
  EXPECT_EQ(ids.size(), 250U);
  ASSERT_EQ(per_subject.size(), 10U);
  for (const auto& [subject, count] : per_subject) EXPECT_EQ(count, 25) << subject;
}

TEST(BenchmarkDefinition, TuningSetIsApartFromThePaperSet) {
  const auto paper = read_benchmark_definition(kBenchmarks / "paper_250.yaml");
  const auto tuning = read_benchmark_definition(kBenchmarks / "tuning.yaml");
  EXPECT_EQ(tuning.demonstrations.size(), 40U);
  std::set<std::uint64_t> paper_seeds;
  std::set<std::string> paper_ids;
  for (const auto& spec : paper.demonstrations) {
    paper_seeds.insert(spec.seed);
    paper_ids.insert(demonstration_id(spec));
  }
  std::map<Task, int> per_task;
  for (const auto& spec : tuning.demonstrations) {
    EXPECT_FALSE(paper_seeds.contains(spec.seed)) << spec.seed;
    EXPECT_FALSE(paper_ids.contains(demonstration_id(spec))) << demonstration_id(spec);
    ++per_task[spec.task];
  }
  EXPECT_EQ(per_task.size(), 10U);
}

TEST(BenchmarkDefinition, ReadsOptionalNoise) {
  const auto benchmark = parse_benchmark_definition(
      "name: n\ndemonstrations:\n  - {task: toast, subject: 3, repetition: 2, seed: 7, noise: 0.03, dropout: 0.1}\n",
      "n.yaml");
  ASSERT_EQ(benchmark.demonstrations.size(), 1U);
  EXPECT_EQ(benchmark.demonstrations[0].task, Task::kToast);
  EXPECT_EQ(benchmark.demonstrations[0].noise_sigma_m, 0.03);
  EXPECT_EQ(benchmark.demonstrations[0].dropout_rate, 0.1);
}

void expect_error(const std::string& yaml, const std::string& expected) {
  try {
    (void)parse_benchmark_definition(yaml, "b.yaml");
    FAIL() << "no error for:\n" << yaml;
  } catch (const InvalidInputError& error) {
    EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
  }
}

TEST(BenchmarkDefinition, BadEntriesNameTheLine) {
  expect_error("name: b\ndemonstrations:\n  - {task: juggle, subject: 1, repetition: 1, seed: 1}\n",
               "b.yaml:3: unknown task 'juggle'");
  expect_error("name: b\ndemonstrations:\n  - {task: toast, subject: 1, seed: 1}\n",
               "b.yaml:3: missing required key 'repetition' in a demonstration");
  expect_error("name: b\ndemonstrations:\n  - {task: toast, subject: x, repetition: 1, seed: 1}\n",
               "b.yaml:3: 'subject' is not a whole number: 'x'");
  expect_error("name: b\ndemonstrations:\n  - {task: toast, subject: 1, repetition: 1, seed: 1, nosie: 0.01}\n",
               "b.yaml:3: unknown key 'nosie' (did you mean 'noise'?)");
  expect_error("name: b\ndemonstrations:\n  - {task: toast, subject: 0, repetition: 1, seed: 1}\n",
               "subject must be 1 or more");
  expect_error(
      "name: b\ndemonstrations:\n  - {task: toast, subject: 1, repetition: 1, seed: 1}\n"
      "  - {task: toast, subject: 1, repetition: 1, seed: 2}\n",
      "b.yaml:4: kitchen_toast_s01_r1 is listed twice");
  expect_error("name: b\ndemonstrations: []\n", "lists no demonstrations");
  expect_error("name: b\ndemonstrations: [\n", "b.yaml:");
}

}  // namespace
}  // namespace showme::dataset
