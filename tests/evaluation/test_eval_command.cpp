// End-to-end test of `showme eval`, run as the real binary on a tiny benchmark: tables on stdout,
// JSON and Markdown files, the same figures whatever the thread count, one line on bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "command_runner.hpp"

namespace {

namespace fs = std::filesystem;
using showme::testing::run_command;

constexpr std::chrono::seconds kTimeout{300};

class EvalCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() / ("showme_eval_test_" + std::to_string(getpid()));
    fs::create_directories(directory_);
    std::ofstream(directory_ / "tiny.yaml") << "name: tiny\n"
                                               "demonstrations:\n"
                                               "  - {task: move_cup, subject: 1, repetition: 1, seed: 11}\n"
                                               "  - {task: cups_on_tray, subject: 2, repetition: 1, seed: 12}\n"
                                               "  - {task: mark_profile, subject: 3, repetition: 2, seed: 13}\n";
  }
  void TearDown() override { fs::remove_all(directory_); }

  static std::string read(const fs::path& path) {
    std::ifstream input(path);
    std::stringstream text;
    text << input.rdbuf();
    return text.str();
  }

  fs::path directory_;
};

TEST_F(EvalCommand, PrintsATablePerNoiseLevelAndWritesJsonAndMarkdown) {
  const auto json = directory_ / "report.json";
  const auto markdown = directory_ / "results.md";
  const auto result = run_command(SHOWME_BINARY,
                                  {"eval", "--benchmark", (directory_ / "tiny.yaml").string(), "--noise", "0,0.03",
                                   "--json", json.string(), "--markdown", markdown.string(), "--explain"},
                                  kTimeout);
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  EXPECT_NE(result.standard_output.find("tiny: noise sigma = 0.000 m"), std::string::npos) << result.standard_output;
  EXPECT_NE(result.standard_output.find("tiny: noise sigma = 0.030 m"), std::string::npos) << result.standard_output;
  EXPECT_NE(result.standard_output.find("overall"), std::string::npos);
  EXPECT_NE(result.standard_output.find("velocity success"), std::string::npos);
  const auto report = nlohmann::json::parse(read(json));
  ASSERT_EQ(report.at("levels").size(), 2u);
  EXPECT_EQ(report.at("levels")[0].at("demonstrations").size(), 3u);
  EXPECT_EQ(report.at("levels")[1].at("noise_sigma_m").get<double>(), 0.03);
  EXPECT_EQ(report.at("levels")[0].at("overall").at("showme").at("demonstrations").get<int>(), 3);
  const auto text = read(markdown);
  EXPECT_NE(text.find("| **overall** |"), std::string::npos) << text;
  EXPECT_NE(text.find("Confusion of interaction classes"), std::string::npos) << text;
}

TEST_F(EvalCommand, TheFiguresDoNotDependOnTheThreadCount) {
  const auto one = directory_ / "one.json";
  const auto two = directory_ / "two.json";
  const auto benchmark = (directory_ / "tiny.yaml").string();
  ASSERT_EQ(run_command(SHOWME_BINARY,
                        {"eval", "--benchmark", benchmark, "--noise", "0.01", "--threads", "1", "--json", one.string()},
                        kTimeout)
                .exit_status,
            0);
  ASSERT_EQ(run_command(SHOWME_BINARY,
                        {"eval", "--benchmark", benchmark, "--noise", "0.01", "--threads", "2", "--json", two.string()},
                        kTimeout)
                .exit_status,
            0);
  EXPECT_EQ(read(one), read(two));
}

TEST_F(EvalCommand, OneMethodOnly) {
  const auto result = run_command(
      SHOWME_BINARY,
      {"eval", "--benchmark", (directory_ / "tiny.yaml").string(), "--noise", "0", "--method", "velocity"}, kTimeout);
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  EXPECT_EQ(result.standard_output.find("showme success"), std::string::npos);
  EXPECT_NE(result.standard_output.find("velocity success"), std::string::npos);
}

TEST_F(EvalCommand, ABadBenchmarkIsOneLineOnStderr) {
  std::ofstream(directory_ / "bad.yaml")
      << "name: bad\ndemonstrations:\n  - {task: juggle, subject: 1, repetition: 1, seed: 1}\n";
  const auto result = run_command(SHOWME_BINARY, {"eval", "--benchmark", (directory_ / "bad.yaml").string()}, kTimeout);
  EXPECT_NE(result.exit_status, 0);
  EXPECT_TRUE(result.standard_output.empty()) << result.standard_output;
  EXPECT_NE(result.standard_error.find("bad.yaml"), std::string::npos) << result.standard_error;
  EXPECT_EQ(std::count(result.standard_error.begin(), result.standard_error.end(), '\n'), 1) << result.standard_error;
}

}  // namespace
