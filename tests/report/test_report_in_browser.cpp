// The report as a person opens it: `showme run` replays the bundled demonstration and `showme
// report` draws it with its video's keyframes and the replica's record; headless Chromium
// (Debian's `chromium`) loads it, a screenshot is taken, and the rendered DOM is checked for every
// section with its plots drawn, and the browser's log for console errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "command_runner.hpp"
#include "temporary_directory.hpp"

namespace showme {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::run_command;

const fs::path kDemonstration = fs::path(SHOWME_EXAMPLES_DIR) / "cups_on_tray";
const fs::path kChromium = "/usr/bin/chromium";
constexpr std::chrono::seconds kTimeout{180};

class ReportInBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kChromium)) GTEST_SKIP() << kChromium << " is not installed (deploy/install-deps.sh installs it)";
    report_ = directory_ / "report.html";
    const std::string poses = (kDemonstration / "poses.csv").string(), scene = (kDemonstration / "scene.yaml").string();
    const CommandResult replayed = run_command(
        SHOWME_BINARY,
        {"run", "--poses", poses, "--scene", scene, "--workcell",
         (kDemonstration / "workcells" / "tray_moved.yaml").string(), "--out", (directory_ / "out").string()},
        kTimeout);
    ASSERT_EQ(replayed.exit_status, 0) << replayed.standard_error;
    const CommandResult reported =
        run_command(SHOWME_BINARY,
                    {"report", "--poses", poses, "--scene", scene, "--video", (kDemonstration / "video.mp4").string(),
                     "--calib", (kDemonstration / "video_calibration.yaml").string(), "--markers",
                     (kDemonstration / "video_markers.yaml").string(), "--replica",
                     (directory_ / "out" / "replica.json").string(), "--out", report_.string()},
                    kTimeout);
    ASSERT_EQ(reported.exit_status, 0) << reported.standard_error;
  }

  // Chromium as the issue says it is started, with a profile of the test's own.
  [[nodiscard]] CommandResult chromium(std::vector<std::string> arguments) const {
    std::vector<std::string> all{"--headless",
                                 "--no-sandbox",
                                 "--disable-gpu",
                                 "--user-data-dir=" + (directory_ / "profile").string(),
                                 "--enable-logging=stderr",
                                 "--v=0"};
    all.insert(all.end(), arguments.begin(), arguments.end());
    all.push_back("file://" + report_.string());
    return run_command(kChromium.string(), all, kTimeout);
  }

  testing::TemporaryDirectory temporary_{"showme-report-test"};
  const fs::path& directory_ = temporary_.path();
  fs::path report_;
};

TEST_F(ReportInBrowser, RendersEverySectionWithoutConsoleErrors) {
  const fs::path screenshot = directory_ / "report.png";
  const CommandResult shot = chromium({"--screenshot=" + screenshot.string(), "--window-size=1000,5200"});
  ASSERT_EQ(shot.exit_status, 0) << shot.standard_error;
  ASSERT_TRUE(fs::exists(screenshot));
  EXPECT_GT(fs::file_size(screenshot), 200'000U) << "a page with charts and photographs, not a blank one";
  // Chromium logs what the page writes to its console as "INFO:CONSOLE:<line>] ..." (the page
  // has no script, so any is wrong) and resources it cannot load as net::ERR_.
  const std::regex console_error(R"(CONSOLE[:(]\d+|Uncaught|Failed to load resource|net::ERR_)");
  EXPECT_FALSE(std::regex_search(shot.standard_error, console_error)) << shot.standard_error;

  const CommandResult dom = chromium({"--dump-dom"});
  ASSERT_EQ(dom.exit_status, 0) << dom.standard_error;
  const std::string& html = dom.standard_output;
  EXPECT_FALSE(std::regex_search(dom.standard_error, console_error)) << dom.standard_error;
  for (const char* id : {"activities", "timeline", "keyframes", "behavior-tree", "replica", "parameters"}) {
    EXPECT_NE(html.find(std::string("<section id=\"") + id + "\""), std::string::npos) << id;
  }
  // Every chart the browser built has a drawn curve with points.
  std::size_t charts = 0;
  for (auto at = html.find("class=\"chart\""); at != std::string::npos; at = html.find("class=\"chart\"", at + 1)) {
    ++charts;
    const std::string chart = html.substr(at, html.find("</svg>", at) - at);
    EXPECT_TRUE(std::regex_search(chart, std::regex(R"(<polyline[^>]*points="[0-9.]+,[0-9.]+ )")))
        << "chart " << charts << " is empty";
  }
  EXPECT_EQ(charts, 4U) << "an HO and an OO chart for each of the two activities";
  EXPECT_TRUE(std::regex_search(html, std::regex(R"(<g class="span-legend" data-span="manipulation"><rect )")))
      << "the charts key their shading";
  EXPECT_NE(html.find("class=\"unit\""), std::string::npos) << "the units on the time axis";
  std::size_t keyframes = 0;
  const std::regex keyframe(
      R"(<figure class="keyframe" data-frame="\d+"><img alt="frame \d+" src="data:image/jpeg;base64,/9j/[A-Za-z0-9+/=]{1000,}">)");
  for (auto match = std::sregex_iterator(html.begin(), html.end(), keyframe); match != std::sregex_iterator(); ++match)
    ++keyframes;
  EXPECT_GE(keyframes, 4U) << "JPEG keyframes of both activities";
  EXPECT_TRUE(std::regex_search(html, std::regex(R"(<g class="bt-node" data-kind="MoveTo")")))
      << "the tree's action nodes drawn";
  EXPECT_TRUE(std::regex_search(html, std::regex(R"(<path class="bt-edge")")));
  EXPECT_TRUE(std::regex_search(html, std::regex(R"(<polyline data-path="tip" points="([0-9.]+,[0-9.]+ ){100})")))
      << "the tip's path";
  EXPECT_TRUE(std::regex_search(html, std::regex(R"(<polyline data-path="cup_1" points="([0-9.]+,[0-9.]+ ){20})")))
      << "a carried cup's path";
  EXPECT_NE(html.find("class=\"final\" data-object=\"cup_2\""), std::string::npos) << "the final arrangement";
  EXPECT_NE(html.find("class=\"initial\" data-object=\"cup_2\""), std::string::npos) << "the initial arrangement";
  EXPECT_NE(html.find("<table class=\"placements\">"), std::string::npos) << "demonstrated against achieved poses";
}

}  // namespace
}  // namespace showme
