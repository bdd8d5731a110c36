// What perception would measure in a rendered frame: ArUco detections and each marker's pose in
// the table frame from solvePnP with the written calibration, for the tests to compare with truth.
#pragma once

#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>

#include "showme/core/pose.hpp"
#include "showme/video_synthesis/camera_model.hpp"

namespace showme::video_synthesis::testing {

struct Detection {
  std::vector<cv::Point2f> corners;
};

inline std::map<int, Detection> detect_markers(const cv::Mat& image) {
  auto parameters = cv::aruco::DetectorParameters::create();
  parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(image, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), corners, ids, parameters);
  std::map<int, Detection> found;
  for (std::size_t i = 0; i < ids.size(); ++i) found[ids[i]] = {corners[i]};
  return found;
}

// T_table_marker from the four corners, as perception would compute it.
inline Pose marker_pose_in_table(const Detection& detection, double side, const CameraModel& camera) {
  const float h = static_cast<float>(side / 2.0);
  const std::vector<cv::Point3f> object{{-h, h, 0.0F}, {h, h, 0.0F}, {h, -h, 0.0F}, {-h, -h, 0.0F}};
  cv::Vec3d rvec;
  cv::Vec3d tvec;
  cv::solvePnP(object, detection.corners, camera.camera_matrix, camera.distortion, rvec, tvec, false,
               cv::SOLVEPNP_IPPE_SQUARE);
  cv::Matx33d rotation;
  cv::Rodrigues(rvec, rotation);
  Eigen::Isometry3d camera_from_marker = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) camera_from_marker.linear()(r, c) = rotation(r, c);
    camera_from_marker.translation()(r) = tvec[r];
  }
  return Pose::from_isometry(camera.camera_in_table.to_isometry() * camera_from_marker);
}

// Heading of the marker's x axis in the table plane, radians.
inline double yaw_of(const Pose& pose) {
  const Eigen::Vector3d x = pose.orientation * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

inline double angle_difference_deg(double a, double b) {
  double d = std::remainder(a - b, 2.0 * std::numbers::pi);
  return std::abs(d) * 180.0 / std::numbers::pi;
}

inline Pose pose_at(double x, double y, double z, double yaw_deg) {
  Pose pose;
  pose.position = Eigen::Vector3d(x, y, z);
  pose.orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()));
  return pose;
}

}  // namespace showme::video_synthesis::testing
