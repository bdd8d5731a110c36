// The tools to look with, against the services deploy/launch.sh starts (over loopback, on a domain
// of this test's own): `showme echo showme/v2/scene_graphs --count 10` prints ten JSON lines while
// the bundled demonstration runs, and `showme topics` lists the topics with their writers and
// readers. A name that is no topic of the project is refused with the known names.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "command_runner.hpp"
#include "temporary_directory.hpp"

namespace showme {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr const char* kDomain = "104";  // no other test's
const fs::path kShowme{SHOWME_BINARY};
const fs::path kLaunch = fs::path(SHOWME_SOURCE_DIR) / "deploy" / "launch.sh";

TEST(LaunchTools, EchoPrintsTenSceneGraphsAndTopicsListsTheWriters) {
  testing::use_loopback_dds_configuration();
  const testing::TemporaryDirectory out("showme-launch-tools");
  testing::ChildProcess echo(kShowme.string(),
                             {"echo", "showme/v2/scene_graphs", "--count", "10", "--domain", kDomain});
  testing::ChildProcess launch(kLaunch.string(), {"--out", out.path().string(), "--domain", kDomain, "--bin",
                                                  fs::path(SHOWME_PLANNER_BINARY).parent_path().string()});

  std::optional<std::string> first = echo.read_line(120s);
  ASSERT_TRUE(first) << "no scene graph within 120 s";
  // The services are up: discovery sees the analysis writing the scene graphs.
  const auto topics = testing::run_command(kShowme.string(), {"topics", "--domain", kDomain, "--seconds", "2"}, 60s);
  ASSERT_EQ(topics.exit_status, 0) << topics.standard_error;
  std::cout << topics.standard_output;
  EXPECT_TRUE(std::regex_search(topics.standard_output,
                                std::regex(R"(showme/v2/scene_graphs +\S*SceneGraph +[1-9][0-9]* +[0-9]+\n)")))
      << topics.standard_output;
  EXPECT_TRUE(std::regex_search(topics.standard_output,
                                std::regex(R"(showme/v2/element_poses +\S*ElementPoses +[1-9][0-9]* +[1-9][0-9]*\n)")))
      << topics.standard_output;

  std::vector<std::string> lines{*first};
  while (lines.size() < 10) {
    const auto line = echo.read_line(60s);
    ASSERT_TRUE(line) << "only " << lines.size() << " scene graphs";
    lines.push_back(*line);
  }
  for (const auto& line : lines) {
    const auto json = nlohmann::json::parse(line);  // throws, failing the test, unless JSON
    EXPECT_EQ(json.at("demonstration").get<std::string>(), "cups_on_tray") << line;
    EXPECT_TRUE(json.at("hand").is_string()) << line;
    EXPECT_TRUE(json.at("frame").is_number_unsigned()) << line;
    EXPECT_TRUE(json.at("nodes").is_array()) << line;
  }
  EXPECT_EQ(echo.wait_for_exit(10s), std::optional<int>(0));
  EXPECT_FALSE(echo.read_line(1s)) << "more than 10 lines";
  EXPECT_EQ(launch.wait_for_exit(180s), std::optional<int>(0));
}

TEST(LaunchTools, EchoOfAnUnknownTopicNamesTheKnownOnes) {
  const auto result = testing::run_command(kShowme.string(), {"echo", "showme/v1/scene_graphs", "--count", "1"}, 30s);
  EXPECT_NE(result.exit_status, 0);
  EXPECT_EQ(result.standard_output, "");
  EXPECT_NE(result.standard_error.find("showme/v1/scene_graphs"), std::string::npos) << result.standard_error;
  EXPECT_NE(result.standard_error.find("showme/v2/scene_graphs"), std::string::npos) << result.standard_error;
  EXPECT_NE(result.standard_error.find("showme/v2/node_statuses"), std::string::npos) << result.standard_error;
}

}  // namespace
}  // namespace showme
