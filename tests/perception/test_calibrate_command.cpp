// `showme calibrate`, run as the real binary on a directory of rendered board views and on a
// rendered video: the calibration YAML it writes holds the camera the views were rendered with
// (fx, fy, cx, cy within 1 %) and the reprojection error it printed; too few views, images of
// two sizes and a board given twice fail with one line on stderr and no file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fmt/format.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "command_runner.hpp"
#include "rendered_charuco_views.hpp"
#include "showme/perception/camera_calibration.hpp"
#include "showme/perception/charuco_board.hpp"

namespace showme::perception {
namespace {

namespace fs = std::filesystem;
using showme::testing::CommandResult;
using showme::testing::run_command;

const fs::path kShowme{SHOWME_BINARY};
constexpr std::chrono::seconds kTimeout{300};
constexpr int kViews = 14;

class CalibrateCommand : public ::testing::Test {
 protected:
  // The views are rendered once (the slow part) and written as PNG files for every test.
  static void SetUpTestSuite() {
    views_dir_ = new fs::path(fs::temp_directory_path() / ("showme-calibrate-views-" + std::to_string(::getpid())));
    fs::remove_all(*views_dir_);
    fs::create_directories(*views_dir_);
    const testing::CharucoViewRenderer renderer(CharucoBoardDescription{}, testing::reference_camera());
    const auto poses = renderer.calibration_poses(kViews, 7401);
    for (int i = 0; i < kViews; ++i) {
      cv::imwrite((*views_dir_ / fmt::format("view_{:02}.png", i)).string(),
                  renderer.render(poses[static_cast<std::size_t>(i)], 500u + static_cast<unsigned>(i)));
    }
  }
  static void TearDownTestSuite() {
    fs::remove_all(*views_dir_);
    delete views_dir_;
    views_dir_ = nullptr;
  }

  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("showme-calibrate-test-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static CommandResult showme(const std::vector<std::string>& arguments) {
    std::vector<std::string> all{"calibrate"};
    all.insert(all.end(), arguments.begin(), arguments.end());
    return run_command(kShowme.string(), all, kTimeout);
  }

  static std::vector<fs::path> view_files() {
    std::vector<fs::path> files;
    for (int i = 0; i < kViews; ++i) files.push_back(*views_dir_ / fmt::format("view_{:02}.png", i));
    return files;
  }

  static void expect_reference_camera(const CameraCalibration& calibration) {
    const auto truth = testing::reference_camera();
    for (const auto& [r, c, name] :
         {std::tuple{0, 0, "fx"}, std::tuple{1, 1, "fy"}, std::tuple{0, 2, "cx"}, std::tuple{1, 2, "cy"}}) {
      const double expected = truth.camera_matrix(r, c);
      EXPECT_NEAR(calibration.camera_matrix(r, c), expected, 0.01 * expected) << name;
      std::cout << fmt::format("{} {:.2f} (true {:.2f})\n", name, calibration.camera_matrix(r, c), expected);
    }
    EXPECT_EQ(calibration.image_size, truth.image_size);
    ASSERT_TRUE(calibration.reprojection_error_px.has_value());
    EXPECT_LT(*calibration.reprojection_error_px, 0.5);
  }

  // The number on stdout's "reprojection error: X px RMS" line.
  static double printed_error(const std::string& output) {
    std::smatch match;
    const std::regex line(R"(reprojection error: ([0-9.]+) px RMS)");
    if (!std::regex_search(output, match, line)) return -1.0;
    return std::stod(match[1]);
  }

  static fs::path* views_dir_;
  fs::path dir_;
};
fs::path* CalibrateCommand::views_dir_ = nullptr;

TEST_F(CalibrateCommand, ImageDirectoryGivesTheRenderedCamera) {
  const auto out = dir_ / "calib" / "camera.yaml";
  const auto result = showme({"--images", views_dir_->string(), "--out", out.string()});
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  std::cout << result.standard_output;
  EXPECT_NE(result.standard_output.find(fmt::format("views used: {} of {}", kViews, kViews)), std::string::npos)
      << result.standard_output;
  EXPECT_NE(result.standard_output.find("view_03.png"), std::string::npos);  // one line per view
  const auto calibration = read_camera_calibration(out);
  expect_reference_camera(calibration);
  EXPECT_NEAR(printed_error(result.standard_output), *calibration.reprojection_error_px, 5e-4);
}

TEST_F(CalibrateCommand, VideoEveryNthFrameGivesTheRenderedCamera) {
  // Each view held for three frames, as a slow hand would; --every 3 takes one of each.
  const auto video = dir_ / "board.avi";
  {
    cv::VideoWriter writer(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30.0, cv::Size(800, 600),
                           false);
    ASSERT_TRUE(writer.isOpened());
    for (const auto& file : view_files()) {
      const cv::Mat frame = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
      for (int repeat = 0; repeat < 3; ++repeat) writer.write(frame);
    }
  }
  const auto out = dir_ / "camera.yaml";
  const auto result = showme({"--video", video.string(), "--every", "3", "--out", out.string()});
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  std::cout << result.standard_output;
  EXPECT_NE(result.standard_output.find(fmt::format("of {}", kViews)), std::string::npos) << result.standard_output;
  EXPECT_NE(result.standard_output.find("frame 39"), std::string::npos) << result.standard_output;
  EXPECT_EQ(result.standard_output.find("frame 40"), std::string::npos) << result.standard_output;
  expect_reference_camera(read_camera_calibration(out));
}

TEST_F(CalibrateCommand, TooFewViewsFailWithHowManyWereFoundAndNeeded) {
  const auto files = view_files();
  const auto out = dir_ / "camera.yaml";
  const auto result =
      showme({"--images", files[0].string(), files[1].string(), files[2].string(), "--out", out.string()});
  EXPECT_NE(result.exit_status, 0);
  EXPECT_NE(result.standard_error.find("only 3 of the 3 views"), std::string::npos) << result.standard_error;
  EXPECT_NE(result.standard_error.find("needs 8"), std::string::npos) << result.standard_error;
  EXPECT_EQ(std::count(result.standard_error.begin(), result.standard_error.end(), '\n'), 1) << result.standard_error;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CalibrateCommand, ImagesOfTwoSizesFailNamingTheImage) {
  const auto files = view_files();
  fs::copy_file(files[0], dir_ / "a.png");
  cv::Mat smaller;
  cv::resize(cv::imread(files[1].string(), cv::IMREAD_GRAYSCALE), smaller, cv::Size(640, 480));
  cv::imwrite((dir_ / "b.png").string(), smaller);
  const auto result = showme({"--images", dir_.string(), "--out", (dir_ / "camera.yaml").string()});
  EXPECT_NE(result.exit_status, 0);
  EXPECT_NE(result.standard_error.find("b.png: the image is 640x480 but the views before it are 800x600"),
            std::string::npos)
      << result.standard_error;
  EXPECT_FALSE(fs::exists(dir_ / "camera.yaml"));
}

TEST_F(CalibrateCommand, BoardFileAndBoardOptionsTogetherAreRefused) {
  write_charuco_board(CharucoBoardDescription{}, dir_ / "board.yaml");
  const auto result = showme({"--images", views_dir_->string(), "--board", (dir_ / "board.yaml").string(),
                              "--squares-x", "6", "--out", (dir_ / "camera.yaml").string()});
  EXPECT_NE(result.exit_status, 0);
  EXPECT_NE(result.standard_error.find("not both"), std::string::npos) << result.standard_error;
  EXPECT_FALSE(fs::exists(dir_ / "camera.yaml"));
}

TEST_F(CalibrateCommand, ABoardDescribedWithOtherDimensionsIsNotCalibratedWith) {
  // The same prints described as a larger and as a smaller board: no view is used (solving with
  // them gave a "calibration" 56 px off), and the message points at the board description.
  for (const auto& [x, y] : {std::pair{"6", "8"}, std::pair{"4", "6"}}) {
    const auto result = showme({"--images", views_dir_->string(), "--squares-x", x, "--squares-y", y, "--out",
                                (dir_ / "camera.yaml").string()});
    EXPECT_NE(result.exit_status, 0) << x << "x" << y;
    EXPECT_NE(result.standard_error.find(fmt::format("only 0 of the {} views", kViews)), std::string::npos)
        << result.standard_error;
    EXPECT_NE(result.standard_error.find("not where this board description puts them"), std::string::npos)
        << result.standard_error;
    EXPECT_FALSE(fs::exists(dir_ / "camera.yaml"));
  }
}

// `showme generate --board-views` then `showme calibrate` on what it wrote, as docs/perception.md
// tells a user without a camera to try it: the calibration is the camera the views were rendered
// with (the project's, whose true calibration is written beside the views).
TEST_F(CalibrateCommand, GeneratedBoardViewsGiveTheirTrueCamera) {
  const auto views = dir_ / "views";
  const auto generated =
      run_command(kShowme.string(), {"generate", "--board-views", views.string(), "--views", "14"}, kTimeout);
  ASSERT_EQ(generated.exit_status, 0) << generated.standard_error;
  ASSERT_TRUE(fs::exists(views / "view_13.png"));
  ASSERT_FALSE(fs::exists(views / "view_14.png"));
  const auto out = dir_ / "camera.yaml";
  const auto result =
      showme({"--images", views.string(), "--board", (views / "board.yaml").string(), "--out", out.string()});
  ASSERT_EQ(result.exit_status, 0) << result.standard_error;
  std::cout << result.standard_output;
  const auto truth = read_camera_calibration(views / "true_calibration.yaml");
  const auto calibration = read_camera_calibration(out);
  for (const auto& [r, c, name] :
       {std::tuple{0, 0, "fx"}, std::tuple{1, 1, "fy"}, std::tuple{0, 2, "cx"}, std::tuple{1, 2, "cy"}}) {
    const double expected = truth.camera_matrix(r, c);
    EXPECT_NEAR(calibration.camera_matrix(r, c), expected, 0.01 * expected) << name;
    std::cout << fmt::format("{} {:.2f} (true {:.2f})\n", name, calibration.camera_matrix(r, c), expected);
  }
  EXPECT_EQ(calibration.image_size, truth.image_size);
}

}  // namespace
}  // namespace showme::perception
