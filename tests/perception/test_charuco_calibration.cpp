// ChArUco calibration (issue 6, acceptance 5): a board rendered from 18 poses through a camera of
// known intrinsics and distortion gives back its focal lengths and principal point within 1 %
// and a reprojection error under 0.5 px; too few views and mixed image sizes are refused with
// messages that say what was found and what is needed. Also the board's file and its image.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>

#include "rendered_charuco_views.hpp"
#include "showme/core/error.hpp"
#include "showme/perception/charuco_board.hpp"
#include "showme/perception/charuco_calibration.hpp"

namespace showme::perception {
namespace {

using testing::CharucoViewRenderer;
using testing::reference_camera;

constexpr int kViews = 18;

std::string refusal_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const InvalidInputError& error) {
    return error.what();
  }
  return "";
}

// Rendering is the slow part (about a second a view): every test shares one set of views.
class RenderedViews : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const CharucoViewRenderer renderer(CharucoBoardDescription{}, reference_camera());
    const auto poses = renderer.calibration_poses(kViews, 6032);
    images_ = new std::vector<cv::Mat>();
    for (int i = 0; i < kViews; ++i)
      images_->push_back(renderer.render(poses[static_cast<std::size_t>(i)], 100u + static_cast<unsigned>(i)));
  }
  static void TearDownTestSuite() {
    delete images_;
    images_ = nullptr;
  }
  static std::vector<cv::Mat>* images_;
};
std::vector<cv::Mat>* RenderedViews::images_ = nullptr;

TEST_F(RenderedViews, RecoversTheKnownIntrinsicsWithinOnePercent) {
  const auto truth = reference_camera();
  CharucoCalibrator calibrator(CharucoBoardDescription{});
  for (int i = 0; i < kViews; ++i)
    (void)calibrator.add_view((*images_)[static_cast<std::size_t>(i)], fmt::format("view {}", i));
  const auto result = calibrator.calibrate();

  const auto& k = result.calibration.camera_matrix;
  const double fx = k(0, 0);
  const double fy = k(1, 1);
  const double cx = k(0, 2);
  const double cy = k(1, 2);
  const auto relative = [](double measured, double expected) { return std::abs(measured - expected) / expected; };
  std::cout << fmt::format("views used {} of {}, RMS reprojection error {:.3f} px\n", result.views_used(), kViews,
                           result.rms_px);
  for (const auto& view : result.views) {
    std::cout << fmt::format("  {}: {} markers, {} corners, {}{}\n", view.source, view.markers, view.corners,
                             to_string(view.status), view.rms_px ? fmt::format(", {:.3f} px", *view.rms_px) : "");
  }
  std::cout << fmt::format("fx {:.2f} (true {:.2f}, {:.3f} %)  fy {:.2f} (true {:.2f}, {:.3f} %)\n", fx,
                           truth.camera_matrix(0, 0), 100.0 * relative(fx, truth.camera_matrix(0, 0)), fy,
                           truth.camera_matrix(1, 1), 100.0 * relative(fy, truth.camera_matrix(1, 1)));
  std::cout << fmt::format("cx {:.2f} (true {:.2f}, {:.3f} %)  cy {:.2f} (true {:.2f}, {:.3f} %)\n", cx,
                           truth.camera_matrix(0, 2), 100.0 * relative(cx, truth.camera_matrix(0, 2)), cy,
                           truth.camera_matrix(1, 2), 100.0 * relative(cy, truth.camera_matrix(1, 2)));
  std::cout << fmt::format("distortion {:.4f} (true {:.4f})\n", fmt::join(result.calibration.distortion, " "),
                           fmt::join(truth.distortion, " "));

  EXPECT_GE(result.views_used(), 15);
  EXPECT_LT(relative(fx, truth.camera_matrix(0, 0)), 0.01);
  EXPECT_LT(relative(fy, truth.camera_matrix(1, 1)), 0.01);
  EXPECT_LT(relative(cx, truth.camera_matrix(0, 2)), 0.01);
  EXPECT_LT(relative(cy, truth.camera_matrix(1, 2)), 0.01);
  EXPECT_LT(result.rms_px, 0.5);
  ASSERT_TRUE(result.calibration.reprojection_error_px.has_value());
  EXPECT_EQ(*result.calibration.reprojection_error_px, result.rms_px);
  EXPECT_EQ(result.calibration.image_size, truth.image_size);

  // The whole lens model, not only its four numbers: points across the image undistort to the
  // same rays through the true and the recovered camera.
  std::vector<cv::Point2d> pixels;
  for (int v = 0; v <= 6; ++v) {
    for (int u = 0; u <= 8; ++u) pixels.emplace_back(u * 799.0 / 8.0, v * 599.0 / 6.0);
  }
  std::vector<cv::Point2d> true_rays;
  std::vector<cv::Point2d> recovered_rays;
  const cv::TermCriteria converge(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-14);
  cv::undistortPoints(pixels, true_rays, truth.camera_matrix, truth.distortion, cv::noArray(), truth.camera_matrix,
                      converge);
  cv::undistortPoints(pixels, recovered_rays, k, result.calibration.distortion, cv::noArray(), truth.camera_matrix,
                      converge);
  double worst = 0.0;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    worst = std::max(worst, cv::norm(true_rays[i] - recovered_rays[i]));
  }
  std::cout << fmt::format("largest difference of the undistorted image points: {:.3f} px\n", worst);
  EXPECT_LT(worst, 2.0);
}

TEST_F(RenderedViews, TooFewViewsSayHowManyWereFoundAndHowManyAreNeeded) {
  CharucoCalibrationOptions options;
  options.min_views = 8;
  CharucoCalibrator calibrator(CharucoBoardDescription{}, options);
  for (int i = 0; i < 3; ++i)
    (void)calibrator.add_view((*images_)[static_cast<std::size_t>(i)], fmt::format("view {}", i));
  // A blank frame (board out of view) is a view, but not a usable one.
  (void)calibrator.add_view(cv::Mat(600, 800, CV_8UC1, cv::Scalar(128)), "blank");
  ASSERT_EQ(calibrator.usable_views(), 3);
  EXPECT_EQ(calibrator.views().back().status, ViewStatus::too_few_corners);
  const std::string message = refusal_of([&] { (void)calibrator.calibrate(); });
  EXPECT_NE(message.find("only 3 of the 4 views"), std::string::npos) << message;
  EXPECT_NE(message.find("needs 8"), std::string::npos) << message;
}

TEST_F(RenderedViews, ImagesOfAnotherSizeAreRefusedNamingTheImage) {
  CharucoCalibrator calibrator(CharucoBoardDescription{});
  (void)calibrator.add_view((*images_)[0], "first.png");
  cv::Mat smaller;
  cv::resize((*images_)[1], smaller, cv::Size(640, 480));
  const std::string message = refusal_of([&] { (void)calibrator.add_view(smaller, "second.png"); });
  EXPECT_NE(message.find("second.png"), std::string::npos) << message;
  EXPECT_NE(message.find("640x480"), std::string::npos) << message;
  EXPECT_NE(message.find("800x600"), std::string::npos) << message;
  EXPECT_EQ(calibrator.views().size(), 1U);
}

TEST_F(RenderedViews, ColourFramesAreReadAsTheirGrey) {
  CharucoCalibrator grey(CharucoBoardDescription{});
  CharucoCalibrator colour(CharucoBoardDescription{});
  cv::Mat bgr;
  cv::cvtColor((*images_)[4], bgr, cv::COLOR_GRAY2BGR);
  const auto& from_grey = grey.add_view((*images_)[4], "grey");
  const auto& from_colour = colour.add_view(bgr, "colour");
  EXPECT_GE(from_grey.corners, 12);
  EXPECT_EQ(from_colour.corners, from_grey.corners);
  EXPECT_EQ(from_colour.status, ViewStatus::used);
}

TEST_F(RenderedViews, ManyViewsAreThinnedEvenlyToTheMaximum) {
  CharucoCalibrationOptions options;
  options.max_views = 10;
  CharucoCalibrator calibrator(CharucoBoardDescription{}, options);
  for (int i = 0; i < kViews; ++i)
    (void)calibrator.add_view((*images_)[static_cast<std::size_t>(i)], fmt::format("view {}", i));
  const int usable = calibrator.usable_views();
  ASSERT_GT(usable, 10);
  const auto result = calibrator.calibrate();
  int thinned = 0;
  for (const auto& view : result.views) thinned += view.status == ViewStatus::thinned ? 1 : 0;
  EXPECT_EQ(thinned, usable - 10);
  EXPECT_LE(result.views_used(), 10);
  EXPECT_EQ(result.views.front().status, ViewStatus::used);  // the first and last usable views are kept
}

TEST_F(RenderedViews, ViewsOfAnotherBoardAreNotTakenForIt) {
  CharucoBoardDescription other;
  other.squares_x = 6;
  other.squares_y = 8;
  CharucoCalibrator calibrator(other);
  for (int i = 0; i < kViews; ++i) {
    const auto& view = calibrator.add_view((*images_)[static_cast<std::size_t>(i)], fmt::format("view {}", i));
    EXPECT_EQ(view.status, ViewStatus::not_the_board) << view.source << ": " << to_string(view.status);
  }
  EXPECT_NE(refusal_of([&] { (void)calibrator.calibrate(); }).find("not where this board description puts them"),
            std::string::npos);
}

TEST(CharucoCalibrator, RefusesOptionsThatCannotCalibrate) {
  CharucoCalibrationOptions options;
  options.min_corners_per_view = 30;  // the 5x7 board has 24
  EXPECT_NE(refusal_of([&] { CharucoCalibrator calibrator(CharucoBoardDescription{}, options); }).find("has 24"),
            std::string::npos);
  options = {};
  options.max_views = 5;
  EXPECT_NE(refusal_of([&] { CharucoCalibrator calibrator(CharucoBoardDescription{}, options); }), "");
}

TEST(CharucoBoard, DrawnBoardHasTheStatedResolutionAndEveryCornerIsFound) {
  const CharucoBoardDescription board;
  const double pixels_per_metre = 4000.0;
  const cv::Mat image = draw_charuco_board(board, pixels_per_metre);
  ASSERT_EQ(image.cols, 640);
  ASSERT_EQ(image.rows, 896);
  EXPECT_EQ(image.at<std::uint8_t>(50, 50), 0);  // the top-left square is black
  cv::Mat padded;
  cv::copyMakeBorder(image, padded, 40, 40, 40, 40, cv::BORDER_CONSTANT, cv::Scalar(255));
  const auto charuco = board.make_board();
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(padded, charuco->dictionary, corners, ids);
  EXPECT_EQ(static_cast<int>(ids.size()), board.marker_count());
  cv::Mat charuco_corners;
  cv::Mat charuco_ids;
  EXPECT_EQ(cv::aruco::interpolateCornersCharuco(corners, ids, padded, charuco, charuco_corners, charuco_ids),
            board.corner_count());
}

TEST(CharucoBoard, RefusesBoardsThatCannotBeBuilt) {
  CharucoBoardDescription board;
  board.marker_length = board.square_length;
  EXPECT_NE(refusal_of([&] { board.validate(); }).find("less than the square length"), std::string::npos);
  board = {};
  board.squares_x = 12;
  board.squares_y = 12;
  board.dictionary = "DICT_4X4_50";
  EXPECT_NE(refusal_of([&] { board.validate(); }).find("needs 72 markers"), std::string::npos);
  board = {};
  board.dictionary = "DICT_9X9_1";
  EXPECT_NE(refusal_of([&] { board.validate(); }).find("DICT_9X9_1"), std::string::npos);
}

TEST(CharucoBoard, FileReadsBackAndNamesTheMissingKey) {
  const auto directory = std::filesystem::temp_directory_path() / fmt::format("showme_board_{}", ::getpid());
  std::filesystem::create_directories(directory);
  CharucoBoardDescription board;
  board.squares_x = 5;
  board.squares_y = 8;
  board.square_length = 0.0301;
  board.marker_length = 0.0222;
  board.dictionary = "DICT_6X6_250";
  write_charuco_board(board, directory / "board.yaml");
  EXPECT_EQ(read_charuco_board(directory / "board.yaml"), board);

  const std::string message = refusal_of([] {
    (void)parse_charuco_board("squares_x: 5\nsquares_y: 8\nsquare_length: 0.03\ndictionary: DICT_5X5_100\n", "b.yaml");
  });
  EXPECT_NE(message.find("b.yaml:1: missing required key 'marker_length' in the ChArUco board"), std::string::npos)
      << message;
  const std::string bad_number = refusal_of([] {
    (void)parse_charuco_board(
        "squares_x: five\nsquares_y: 8\nsquare_length: 0.03\nmarker_length: 0.02\ndictionary: DICT_5X5_100\n",
        "b.yaml");
  });
  EXPECT_NE(bad_number.find("b.yaml:1: 'squares_x' is not a whole number"), std::string::npos) << bad_number;
  const std::string typo = refusal_of([] {
    (void)parse_charuco_board(
        "squares_x: 5\nsquares_y: 8\nsquare_length: 0.03\nmarker_lenght: 0.02\ndictionary: DICT_5X5_100\n", "b.yaml");
  });
  EXPECT_EQ(typo, "b.yaml:4: unknown key 'marker_lenght' (did you mean 'marker_length'?)");
  std::filesystem::remove_all(directory);
}

}  // namespace
}  // namespace showme::perception
