#include "showme/video_synthesis/camera_model.hpp"

#include <fmt/format.h>

#include <opencv2/core/persistence.hpp>

#include "showme/core/error.hpp"
#include "showme/video_synthesis/video_write_error.hpp"

namespace showme::video_synthesis {

CameraModel default_camera_model() {
  CameraModel camera;
  // A principal point a little off the centre and unequal tangential terms: a perfect camera would
  // let perception get away with ignoring the calibration.
  camera.camera_matrix = cv::Matx33d(kDefaultFocalLength, 0.0, 642.5,  //
                                     0.0, kDefaultFocalLength, 357.5,  //
                                     0.0, 0.0, 1.0);
  camera.distortion = cv::Vec<double, 5>(0.05, -0.1, 0.001, 0.001, 0.0);
  camera.image_size = cv::Size(1280, 720);
  camera.camera_in_table.position = Eigen::Vector3d(0.0, 0.0, kDefaultCameraHeight);
  // Half a turn about table x: camera z looks down, image up is table +y.
  camera.camera_in_table.orientation = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);
  return camera;
}

void write_calibration(const CameraModel& camera, const std::filesystem::path& path) {
  cv::Matx44d table_from_camera = cv::Matx44d::eye();
  const Eigen::Matrix4d transform = camera.camera_in_table.to_isometry().matrix();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) table_from_camera(r, c) = transform(r, c);
  }
  try {
    cv::FileStorage storage(path.string(), cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!storage.isOpened()) throw VideoWriteError(fmt::format("{}: cannot write the camera calibration", path.string()));
    storage << "camera_matrix" << cv::Mat(camera.camera_matrix);
    storage << "distortion_coefficients" << cv::Mat(camera.distortion);
    storage << "image_width" << camera.image_size.width;
    storage << "image_height" << camera.image_size.height;
    storage << "camera_in_table" << cv::Mat(table_from_camera);
    storage.release();
  } catch (const cv::Exception& error) {
    throw VideoWriteError(fmt::format("{}: cannot write the camera calibration ({})", path.string(), error.msg));
  }
}

CameraModel read_calibration(const std::filesystem::path& path) {
  const auto fail = [&](const std::string& problem) {
    return InvalidInputError(fmt::format("{}: {}", path.string(), problem));
  };
  cv::FileStorage storage;
  try {
    storage.open(path.string(), cv::FileStorage::READ);
  } catch (const cv::Exception& error) {
    throw fail(fmt::format("not a calibration file ({})", error.msg));
  }
  if (!storage.isOpened()) throw fail("cannot open the camera calibration");
  const auto matrix = [&](const char* key, int rows, int cols) {
    cv::Mat value;
    storage[key] >> value;
    if (value.empty()) throw fail(fmt::format("missing '{}'", key));
    if (value.total() != static_cast<std::size_t>(rows * cols)) {
      throw fail(fmt::format("'{}' must hold {}x{} numbers", key, rows, cols));
    }
    value.convertTo(value, CV_64F);
    return value.reshape(1, rows);
  };
  CameraModel camera;
  const cv::Mat k = matrix("camera_matrix", 3, 3);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) camera.camera_matrix(r, c) = k.at<double>(r, c);
  }
  const cv::Mat d = matrix("distortion_coefficients", 5, 1);
  for (int i = 0; i < 5; ++i) camera.distortion[i] = d.at<double>(i, 0);
  if (storage["image_width"].empty() || storage["image_height"].empty()) throw fail("missing 'image_width' or 'image_height'");
  camera.image_size = cv::Size(static_cast<int>(storage["image_width"]), static_cast<int>(storage["image_height"]));
  if (camera.image_size.width <= 0 || camera.image_size.height <= 0) throw fail("the image size must be positive");
  if (!storage["camera_in_table"].empty()) {
    const cv::Mat t = matrix("camera_in_table", 4, 4);
    Eigen::Matrix4d transform;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) transform(r, c) = t.at<double>(r, c);
    }
    Eigen::Isometry3d isometry = Eigen::Isometry3d::Identity();
    // Re-orthonormalize: the file may carry rounded numbers.
    isometry.linear() = Eigen::Quaterniond(transform.block<3, 3>(0, 0)).normalized().toRotationMatrix();
    isometry.translation() = transform.block<3, 1>(0, 3);
    camera.camera_in_table = Pose::from_isometry(isometry);
  }
  return camera;
}

}  // namespace showme::video_synthesis
