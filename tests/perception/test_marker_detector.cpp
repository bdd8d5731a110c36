// Marker corners against exact ones: markers drawn 8x larger (bilinear, a one-pixel ramp centred on
// each edge, which keeps its area) and area-averaged down as a camera's pixels do, at sub-pixel
// offsets, rotations and mild perspective, so the true corners are known to a thousandth of a
// pixel without the renderer.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "showme/core/error.hpp"
#include "showme/perception/marker_detector.hpp"

namespace showme::perception {
namespace {

constexpr int kSupersample = 8;
constexpr int kCellPx = 64;  // texture cell, before warping
constexpr int kCells = 6;    // 4x4 bits + border
const cv::Size kImage{480, 360};

struct Synthetic {
  cv::Mat image;                       // CV_8UC1
  std::array<cv::Point2f, 4> corners;  // true black-square corners, pixel centres at integers
};

// One marker of `side_px` (black square, final pixels) centred at `centre`, turned by `angle`,
// with a perspective tilt; paper 210, ink 30, table 120 around the quiet zone.
Synthetic synthetic_marker(int id, double side_px, cv::Point2d centre, double angle, double tilt) {
  const auto dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::Mat bits;
  cv::aruco::drawMarker(dictionary, id, kCells * kCellPx, bits, 1);
  const int quiet = kCellPx;
  cv::Mat texture;
  cv::copyMakeBorder(bits, texture, quiet, quiet, quiet, quiet, cv::BORDER_CONSTANT, cv::Scalar(255));
  texture.convertTo(texture, CV_8U, (210.0 - 30.0) / 255.0, 30.0);

  // Texture edge coordinates (0 at the outer edge of pixel 0) of the printed square's corners,
  // and where they go in supersampled edge coordinates.
  const double printed = kCells * kCellPx + 2.0 * quiet;
  const double scale = side_px * kSupersample / (kCells * kCellPx);
  std::vector<cv::Point2f> source;
  std::vector<cv::Point2f> target;
  const double half = printed * scale / 2.0;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const cv::Point2d hi_centre = centre * kSupersample;
  const std::array<cv::Point2d, 4> unit{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
  for (std::size_t i = 0; i < 4; ++i) {
    source.emplace_back(static_cast<float>((unit[i].x + 1.0) / 2.0 * printed),
                        static_cast<float>((unit[i].y + 1.0) / 2.0 * printed));
    // Perspective: the side at +x shrinks by `tilt`.
    const double shrink = 1.0 - tilt * (unit[i].x + 1.0) / 2.0;
    const cv::Point2d local(unit[i].x * half, unit[i].y * half * shrink);
    target.emplace_back(static_cast<float>(hi_centre.x + c * local.x - s * local.y),
                        static_cast<float>(hi_centre.y + s * local.x + c * local.y));
  }
  const cv::Mat h = cv::getPerspectiveTransform(source, target);  // edge coordinates to edge coordinates
  // warpPerspective maps pixel centres (integers): shift by half a pixel on both sides.
  const cv::Matx33d to_centre(1, 0, -0.5, 0, 1, -0.5, 0, 0, 1);
  const cv::Matx33d from_centre(1, 0, 0.5, 0, 1, 0.5, 0, 0, 1);
  const cv::Mat h_centres = cv::Mat(to_centre) * h * cv::Mat(from_centre);
  cv::Mat big(kImage.height * kSupersample, kImage.width * kSupersample, CV_8U, cv::Scalar(120));
  cv::warpPerspective(texture, big, h_centres, big.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  Synthetic result;
  cv::resize(big, result.image, kImage, 0, 0, cv::INTER_AREA);
  std::vector<cv::Point2f> black{{static_cast<float>(quiet), static_cast<float>(quiet)},
                                 {static_cast<float>(printed - quiet), static_cast<float>(quiet)},
                                 {static_cast<float>(printed - quiet), static_cast<float>(printed - quiet)},
                                 {static_cast<float>(quiet), static_cast<float>(printed - quiet)}};
  std::vector<cv::Point2f> mapped;
  cv::perspectiveTransform(black, mapped, h);
  for (std::size_t i = 0; i < 4; ++i) {
    // Supersampled edge coordinates -> final edge coordinates -> final pixel-centre coordinates.
    result.corners[i] = mapped[i] / static_cast<float>(kSupersample) - cv::Point2f(0.5F, 0.5F);
  }
  return result;
}

struct CornerErrors {
  double rms{0.0};
  double mean_inward{0.0};  // along the diagonal towards the centre, pixels
  double median_inward{0.0};
  int markers{0};
};

CornerErrors measure(const MarkerDetector& detector, bool blur_and_noise, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double squared = 0.0;
  double inward = 0.0;
  std::vector<double> inwards;
  int corners = 0;
  CornerErrors errors;
  for (int trial = 0; trial < 24; ++trial) {
    const double side = 28.0 + 60.0 * unit(random);
    Synthetic marker = synthetic_marker(trial % 50, side, {200.0 + 80.0 * unit(random), 150.0 + 60.0 * unit(random)},
                                        2.0 * std::numbers::pi * unit(random), 0.15 * unit(random));
    if (blur_and_noise) {
      cv::GaussianBlur(marker.image, marker.image, cv::Size(0, 0), 0.8);
      cv::Mat noise(marker.image.size(), CV_16S);
      cv::randn(noise, 0.0, 2.0);
      cv::Mat sum;
      marker.image.convertTo(sum, CV_16S);
      sum += noise;
      sum.convertTo(marker.image, CV_8U);
    }
    const auto detections = detector.detect(marker.image);
    if (detections.size() != 1) {
      ADD_FAILURE() << "trial " << trial << ": " << detections.size() << " markers found";
      continue;
    }
    ++errors.markers;
    cv::Point2f centre(0.0F, 0.0F);
    for (const auto& corner : marker.corners) centre += corner / 4.0F;
    for (std::size_t i = 0; i < 4; ++i) {
      const cv::Point2f error = detections[0].corners[i] - marker.corners[i];
      squared += error.dot(error);
      const cv::Point2f towards_centre =
          (centre - marker.corners[i]) / static_cast<float>(cv::norm(centre - marker.corners[i]));
      inward += error.dot(towards_centre);
      inwards.push_back(error.dot(towards_centre));
      ++corners;
    }
  }
  errors.rms = std::sqrt(squared / corners);
  errors.mean_inward = inward / corners;
  std::sort(inwards.begin(), inwards.end());
  errors.median_inward = inwards.empty() ? 0.0 : inwards[inwards.size() / 2];
  return errors;
}

TEST(MarkerDetector, EdgeRefinedCornersSitOnTheTrueCornersOfAnAreaSampledMarker) {
  const MarkerDetector refined("DICT_4X4_50");
  MarkerDetectorOptions plain_options;
  plain_options.refine_edges = false;
  plain_options.corner_refinement = cv::aruco::CORNER_REFINE_SUBPIX;
  const MarkerDetector plain("DICT_4X4_50", plain_options);
  const CornerErrors ours = measure(refined, false, 1);
  const CornerErrors subpix = measure(plain, false, 1);
  std::cout << "clean, 28-88 px markers: edge-refined corners RMS " << ours.rms << " px, mean inward "
            << ours.mean_inward << " px; cv::aruco CORNER_REFINE_SUBPIX alone RMS " << subpix.rms << " px, mean inward "
            << subpix.mean_inward << " px, median inward " << subpix.median_inward << " px\n";
  EXPECT_EQ(ours.markers, 24);
  EXPECT_LT(ours.rms, 0.03);
  EXPECT_LT(std::abs(ours.mean_inward), 0.01);
}

TEST(MarkerDetector, BlurAndNoiseAddScatterButNoBias) {
  const MarkerDetector refined("DICT_4X4_50");
  MarkerDetectorOptions plain_options;
  plain_options.refine_edges = false;
  plain_options.corner_refinement = cv::aruco::CORNER_REFINE_SUBPIX;
  const MarkerDetector plain("DICT_4X4_50", plain_options);
  const CornerErrors ours = measure(refined, true, 2);
  const CornerErrors subpix = measure(plain, true, 2);
  std::cout << "blur 0.8 px, noise 2 levels: edge-refined RMS " << ours.rms << " px, mean inward " << ours.mean_inward
            << " px; SUBPIX alone RMS " << subpix.rms << " px, mean inward " << subpix.mean_inward
            << " px, median inward " << subpix.median_inward << " px\n";
  EXPECT_EQ(ours.markers, 24);
  EXPECT_LT(ours.rms, 0.08);
  EXPECT_LT(std::abs(ours.mean_inward), 0.02);
}

TEST(MarkerDetector, AMarkerPartlyCoveredByAFingerIsDroppedOrRight) {
  // A finger (a grey bar with a round tip, between ink and paper) reaching over a marker from
  // its side, to depths from the quiet zone to deep into the black border. cv::aruco still
  // decodes many of these, but the covered side's edge is wrong: a detection must either be
  // dropped as unfitted or sit on the true corners. Some must be dropped, or nothing was tested.
  const MarkerDetector detector("DICT_4X4_50");
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int dropped = 0;
  int kept = 0;
  double worst_kept = 0.0;
  for (int trial = 0; trial < 40; ++trial) {
    const double side = 40.0 + 40.0 * unit(random);
    Synthetic marker =
        synthetic_marker(trial % 50, side, {240.0, 180.0}, 2.0 * std::numbers::pi * unit(random), 0.1 * unit(random));
    // The finger comes from a random direction and ends between 0.7 and 0.4 sides from the
    // centre: over the quiet zone (which ends 2/3 of a side out) and into the border.
    const double direction = 2.0 * std::numbers::pi * unit(random);
    const double reach = side * (0.7 - 0.3 * unit(random));
    const cv::Point2d along(std::cos(direction), std::sin(direction));
    const cv::Point2d tip = cv::Point2d(240.0, 180.0) + along * reach;
    const cv::Point2d base = tip + along * 200.0;
    const int width = static_cast<int>(std::lround(side * 0.35));
    cv::line(marker.image, tip, base, cv::Scalar(150), width, cv::LINE_AA);
    cv::circle(marker.image, tip, width / 2, cv::Scalar(150), cv::FILLED, cv::LINE_AA);
    std::vector<MarkerDetection> unfitted;
    const auto detections = detector.detect(marker.image, &unfitted);
    if (detections.empty()) {
      dropped += static_cast<int>(unfitted.size());
      continue;
    }
    ASSERT_EQ(detections.size(), 1u);
    ++kept;
    for (std::size_t i = 0; i < 4; ++i) {
      worst_kept = std::max(worst_kept, static_cast<double>(cv::norm(detections[0].corners[i] - marker.corners[i])));
    }
  }
  std::cout << "finger over a marker: " << kept << " kept (worst corner " << worst_kept << " px), " << dropped
            << " dropped as partly covered, of 40\n";
  EXPECT_LT(worst_kept, 0.5);
  EXPECT_GT(dropped, 0);
}

TEST(MarkerDetector, ReadsGreyAndBgrAlikeAndRefusesOtherImages) {
  const Synthetic marker = synthetic_marker(7, 60.0, {240.0, 180.0}, 0.3, 0.0);
  const MarkerDetector detector("DICT_4X4_50");
  cv::Mat bgr;
  cv::cvtColor(marker.image, bgr, cv::COLOR_GRAY2BGR);
  const auto from_grey = detector.detect(marker.image);
  const auto from_bgr = detector.detect(bgr);
  ASSERT_EQ(from_grey.size(), 1U);
  ASSERT_EQ(from_bgr.size(), 1U);
  EXPECT_EQ(from_grey[0].id, 7);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_LT(cv::norm(from_grey[0].corners[i] - from_bgr[0].corners[i]), 1e-3);
  EXPECT_THROW((void)detector.detect(cv::Mat(10, 10, CV_32FC1, cv::Scalar(0))), InvalidInputError);
}

TEST(MarkerDetector, RefusesAnUnknownDictionaryAndUnusableOptions) {
  EXPECT_THROW(MarkerDetector("DICT_9X9_1"), InvalidInputError);
  MarkerDetectorOptions options;
  options.min_marker_perimeter_rate = 0.0;
  EXPECT_THROW(MarkerDetector("DICT_4X4_50", options), InvalidInputError);
  options = {};
  options.threshold_window_max = 2;
  EXPECT_THROW(MarkerDetector("DICT_4X4_50", options), InvalidInputError);
  options = {};
  options.corner_refinement = 17;
  EXPECT_THROW(MarkerDetector("DICT_4X4_50", options), InvalidInputError);
}

TEST(MarkerDetector, ParametersAreTheOnesTheOptionsSay) {
  MarkerDetectorOptions options;
  options.threshold_window_min = 5;
  options.threshold_window_max = 15;
  options.threshold_window_step = 5;
  options.min_marker_perimeter_rate = 0.05;
  const auto parameters = detector_parameters(options);
  EXPECT_EQ(parameters->adaptiveThreshWinSizeMin, 5);
  EXPECT_EQ(parameters->adaptiveThreshWinSizeMax, 15);
  EXPECT_EQ(parameters->adaptiveThreshWinSizeStep, 5);
  EXPECT_DOUBLE_EQ(parameters->minMarkerPerimeterRate, 0.05);
  EXPECT_EQ(parameters->cornerRefinementMethod, cv::aruco::CORNER_REFINE_NONE);
}

}  // namespace
}  // namespace showme::perception
