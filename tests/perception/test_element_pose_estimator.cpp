// Pose estimation from corners projected exactly through the default camera, plus Gaussian corner
// noise: which IPPE solution a flat marker gets, how two markers of one element are fused, the
// table frame from the reference marker, and what happens to ids the map does not list.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

#include "rendered_scenes.hpp"
#include "showme/core/error.hpp"
#include "showme/perception/element_pose_estimator.hpp"
#include "showme/video_synthesis/camera_model.hpp"

namespace showme::perception {
namespace {

using testing::pose_of;

const video_synthesis::CameraModel kCamera = video_synthesis::default_camera_model();

// Where the camera sees a marker of `side` at T_table_marker, with corner noise.
MarkerDetection observe(int id, double side, const Pose& table_from_marker, double noise_px, std::mt19937_64& random) {
  testing::MarkerTruth truth;
  truth.side = side;
  truth.table_from_marker = table_from_marker;
  auto corners = testing::projected_corners(truth, kCamera);
  std::normal_distribution<float> noise(0.0F, static_cast<float>(noise_px));
  for (auto& corner : corners) corner += cv::Point2f(noise(random), noise(random));
  return {id, corners};
}

// The default camera's intrinsics only: where it hangs is for perception to find out.
CameraCalibration intrinsics_only() {
  CameraCalibration calibration;
  calibration.camera_matrix = kCamera.camera_matrix;
  calibration.distortion.assign(kCamera.distortion.val, kCamera.distortion.val + 5);
  calibration.image_size = kCamera.image_size;
  return calibration;
}

double tilt_deg(const Pose& pose) {
  const double z = (pose.orientation * Eigen::Vector3d::UnitZ()).z();
  return std::acos(std::clamp(z, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

MarkerMap one_object_map() {
  MarkerMap map;
  map.markers = {{0, "hand", 0.05, Pose{}}, {1, "cup", 0.04, pose_of({0.0, 0.0, 0.10}, 0.0)}};
  map.table_reference = TableReference{49, 0.08, pose_of({-0.6, 0.3, 0.0}, 0.0)};
  return map;
}

// A flat 4 cm marker anywhere in view at 0.6-1.2 m: the two IPPE poses reproject within the
// noise of each other, and the lower error alone picks the tilted one often; the tabletop prior
// does not.
TEST(ElementPoseEstimator, FlatMarkersGetTheSolutionThatFacesUp) {
  const MarkerMap map = one_object_map();
  ElementPoseEstimator estimator(video_synthesis::calibration_of(kCamera), map);
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const cv::Mat camera_matrix(kCamera.camera_matrix);
  const cv::Mat distortion(kCamera.distortion);
  // A 4 cm marker's tilt scatters by a few degrees under this noise; the other IPPE solution is
  // tilted by about twice the viewing angle, 15-60 degrees off axis.
  constexpr double kFlipped = 12.0;
  int trials = 0;
  int flipped_by_prior = 0;
  int flipped_by_error = 0;
  double worst_tilt = 0.0;
  for (int i = 0; i < 300; ++i) {
    const double top = 1.0 - (0.6 + 0.6 * unit(random));  // marker depth 0.6-1.2 m below a camera at 1 m
    const double depth = 1.0 - top;
    const double x = (2.0 * unit(random) - 1.0) * 0.9 * depth * 640.0 / 900.0;
    const double y = (2.0 * unit(random) - 1.0) * 0.9 * depth * 360.0 / 900.0;
    const Pose cup = pose_of({x, y, top - 0.10}, 2.0 * std::numbers::pi * unit(random));
    const Pose marker = cup * map.markers[1].element_from_marker;
    const MarkerDetection detection = observe(1, 0.04, marker, 0.15, random);
    const auto result = estimator.estimate(std::vector<MarkerDetection>{detection});
    ASSERT_EQ(result.elements.size(), 1U);
    ++trials;
    const double tilt = tilt_deg(result.elements[0].pose);
    worst_tilt = std::max(worst_tilt, tilt);
    flipped_by_prior += tilt > kFlipped ? 1 : 0;
    // The lower reprojection error alone.
    const double h = 0.02;
    const std::vector<cv::Point3d> object{{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
    std::vector<cv::Point2d> image(detection.corners.begin(), detection.corners.end());
    std::vector<cv::Mat> rvecs;
    std::vector<cv::Mat> tvecs;
    cv::Mat errors;
    cv::solvePnPGeneric(object, image, camera_matrix, distortion, rvecs, tvecs, false, cv::SOLVEPNP_IPPE_SQUARE,
                        cv::noArray(), cv::noArray(), errors);
    const std::size_t lowest = errors.at<double>(0) <= errors.at<double>(1) ? 0 : 1;
    cv::Matx33d rotation;
    cv::Rodrigues(rvecs[lowest], rotation);
    // Marker z in the table frame: the camera looks straight down, so table z = -camera z.
    const double z_in_table = -rotation(2, 2);
    flipped_by_error += std::acos(std::clamp(z_in_table, -1.0, 1.0)) * 180.0 / std::numbers::pi > kFlipped ? 1 : 0;
  }
  std::cout << trials << " flat 4 cm markers, corner noise 0.15 px: tilted more than " << kFlipped << " deg "
            << flipped_by_prior << " times with the tabletop prior (worst tilt " << worst_tilt << " deg), "
            << flipped_by_error << " times by the lower reprojection error alone\n";
  EXPECT_EQ(flipped_by_prior, 0);
}

// The book's two markers: one solvePnP over all eight corners against each marker's pose carried
// to the element and averaged by 1/error². The joint fit is the default because it is the better.
TEST(ElementPoseEstimator, JointFitOfTwoMarkersBeatsTheWeightedAverage) {
  MarkerMap map;
  map.markers = {{5, "book", 0.05, pose_of({-0.05, 0.0, 0.04}, 0.0)},
                 {6, "book", 0.05, pose_of({0.05, 0.0, 0.04}, 0.0)}};
  EstimatorOptions joint_options;
  EstimatorOptions average_options;
  average_options.fusion = MarkerFusion::weighted_average;
  ElementPoseEstimator joint(video_synthesis::calibration_of(kCamera), map, joint_options);
  ElementPoseEstimator average(video_synthesis::calibration_of(kCamera), map, average_options);
  std::mt19937_64 random(4);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double joint_position = 0.0;
  double average_position = 0.0;
  double joint_angle = 0.0;
  double average_angle = 0.0;
  const int trials = 300;
  for (int i = 0; i < trials; ++i) {
    const Pose book =
        pose_of({(unit(random) - 0.5) * 0.9, (unit(random) - 0.5) * 0.5, 0.0}, 2.0 * std::numbers::pi * unit(random));
    const std::vector<MarkerDetection> detections{
        observe(5, 0.05, book * map.markers[0].element_from_marker, 0.15, random),
        observe(6, 0.05, book * map.markers[1].element_from_marker, 0.15, random)};
    const auto a = joint.estimate(detections);
    const auto b = average.estimate(detections);
    ASSERT_EQ(a.elements.size(), 1U);
    ASSERT_EQ(b.elements.size(), 1U);
    EXPECT_EQ(a.observations[0].markers, 2);
    joint_position += (a.elements[0].pose.position - book.position).squaredNorm();
    average_position += (b.elements[0].pose.position - book.position).squaredNorm();
    joint_angle += std::pow(a.elements[0].pose.orientation.angularDistance(book.orientation), 2);
    average_angle += std::pow(b.elements[0].pose.orientation.angularDistance(book.orientation), 2);
  }
  const auto rms = [&](double sum) { return std::sqrt(sum / trials); };
  std::cout << "two 5 cm markers 10 cm apart at 1 m, corner noise 0.15 px: joint solvePnP RMS "
            << 1000.0 * rms(joint_position) << " mm, " << rms(joint_angle) * 180.0 / std::numbers::pi
            << " deg; weighted average RMS " << 1000.0 * rms(average_position) << " mm, "
            << rms(average_angle) * 180.0 / std::numbers::pi << " deg\n";
  EXPECT_LT(rms(joint_position), rms(average_position));
  EXPECT_LT(rms(joint_angle), rms(average_angle));
}

// Sightings of the reference with noise and one in ten grossly wrong (a corner 3 px off, as a
// hand's edge over it would put it): the running estimate stays on the camera's true pose.
TEST(ElementPoseEstimator, TableFrameFromTheReferenceIgnoresOutlyingSightings) {
  const MarkerMap map = one_object_map();
  ElementPoseEstimator estimator(intrinsics_only(), map);  // the reference marker is the only source
  std::mt19937_64 random(5);
  EXPECT_FALSE(estimator.table_from_camera());
  const auto first =
      estimator.estimate(std::vector<MarkerDetection>{observe(0, 0.05, pose_of({0.1, 0.0, 0.1}, 0.3), 0.1, random)});
  EXPECT_FALSE(first.table_frame_known);
  EXPECT_TRUE(first.elements.empty()) << "no poses before the table frame is known";
  EXPECT_EQ(first.observations.size(), 1U);
  for (int i = 0; i < 120; ++i) {
    MarkerDetection reference = observe(49, 0.08, map.table_reference->table_from_marker, 0.1, random);
    if (i % 10 == 3) reference.corners[i % 4] += cv::Point2f(3.0F, -2.0F);
    (void)estimator.estimate(std::vector<MarkerDetection>{reference});
  }
  const auto estimate = estimator.table_from_camera();
  ASSERT_TRUE(estimate);
  const double position_error = (estimate->position - kCamera.camera_in_table.position).norm();
  const double angle_error =
      estimate->orientation.angularDistance(kCamera.camera_in_table.orientation) * 180.0 / std::numbers::pi;
  std::cout << "table frame after 120 sightings (12 outliers): " << 1000.0 * position_error << " mm, " << angle_error
            << " deg off\n";
  EXPECT_LT(position_error, 0.0015);
  EXPECT_LT(angle_error, 0.1);
  const Pose hand = pose_of({0.1, 0.0, 0.1}, 0.3);
  const auto later = estimator.estimate(std::vector<MarkerDetection>{observe(0, 0.05, hand, 0.0, random)});
  ASSERT_EQ(later.elements.size(), 1U);
  EXPECT_LT((later.elements[0].pose.position - hand.position).norm(), 0.003);
}

TEST(ElementPoseEstimator, UnknownIdsAreCountedAndAnIdSeenTwiceIsDropped) {
  ElementPoseEstimator estimator(video_synthesis::calibration_of(kCamera), one_object_map());
  std::mt19937_64 random(6);
  const Pose hand = pose_of({0.1, 0.1, 0.1}, 0.0);
  const Pose cup_marker = pose_of({-0.2, 0.0, 0.1}, 0.5);
  const std::vector<MarkerDetection> detections{observe(0, 0.05, hand, 0.0, random),
                                                observe(1, 0.04, cup_marker, 0.0, random),
                                                observe(1, 0.04, pose_of({0.3, -0.1, 0.1}, 0.0), 0.0, random),
                                                observe(17, 0.05, pose_of({-0.3, -0.2, 0.0}, 0.0), 0.0, random)};
  const auto result = estimator.estimate(detections);
  EXPECT_EQ(result.unknown_ids, std::vector<int>{17});
  EXPECT_EQ(result.duplicate_ids, std::vector<int>{1});
  ASSERT_EQ(result.elements.size(), 1U);
  EXPECT_EQ(result.elements[0].name, "hand");
  EXPECT_LT((result.elements[0].pose.position - hand.position).norm(), 0.001);
}

TEST(ElementPoseEstimator, TableFrameSourcesAreTheOnesAskedFor) {
  const MarkerMap map = one_object_map();
  const auto calibration = video_synthesis::calibration_of(kCamera);
  std::mt19937_64 random(7);
  const Pose hand = pose_of({0.1, 0.1, 0.1}, 0.2);
  const std::vector<MarkerDetection> seen{observe(0, 0.05, hand, 0.0, random)};

  EstimatorOptions options;
  options.table_frame = TableFrameSource::camera;
  ElementPoseEstimator in_camera(calibration, map, options);
  const auto camera_result = in_camera.estimate(seen);
  ASSERT_EQ(camera_result.elements.size(), 1U);
  const Pose expected = kCamera.camera_in_table.inverse() * hand;
  EXPECT_LT((camera_result.elements[0].pose.position - expected.position).norm(), 0.001);

  options.table_frame = TableFrameSource::calibration;
  ElementPoseEstimator from_calibration(calibration, map, options);
  const auto calibration_result = from_calibration.estimate(seen);
  ASSERT_EQ(calibration_result.elements.size(), 1U);
  EXPECT_LT((calibration_result.elements[0].pose.position - hand.position).norm(), 0.001);

  options.table_frame = TableFrameSource::reference_marker;
  ElementPoseEstimator from_reference(calibration, map, options);
  EXPECT_TRUE(from_reference.estimate(seen).elements.empty()) << "the reference has not been seen yet";

  options.table_frame = TableFrameSource::calibration;
  EXPECT_THROW(ElementPoseEstimator(intrinsics_only(), map, options), InvalidInputError);
  MarkerMap without_reference = map;
  without_reference.table_reference.reset();
  options.table_frame = TableFrameSource::reference_marker;
  EXPECT_THROW(ElementPoseEstimator(calibration, without_reference, options), InvalidInputError);
  MarkerMap twice = map;
  twice.markers.push_back({0, "other", 0.05, Pose{}});
  EXPECT_THROW(ElementPoseEstimator(calibration, twice), InvalidInputError);
}

}  // namespace
}  // namespace showme::perception
