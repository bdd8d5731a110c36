#include "showme/video_synthesis/camera_model.hpp"

#include <fmt/format.h>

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

perception::CameraCalibration calibration_of(const CameraModel& camera) {
  perception::CameraCalibration calibration;
  calibration.camera_matrix = camera.camera_matrix;
  calibration.distortion.assign(camera.distortion.val, camera.distortion.val + 5);
  calibration.image_size = camera.image_size;
  calibration.camera_in_table = camera.camera_in_table;
  return calibration;
}

void write_calibration(const CameraModel& camera, const std::filesystem::path& path) {
  try {
    perception::write_camera_calibration(calibration_of(camera), path);
  } catch (const OutputError& error) {
    throw VideoWriteError(error.what());
  }
}

CameraModel read_calibration(const std::filesystem::path& path) {
  const perception::CameraCalibration calibration = perception::read_camera_calibration(path);
  if (calibration.distortion.size() > 5) {
    throw InvalidInputError(fmt::format("{}: the renderer models 5 distortion terms, the file has {}", path.string(),
                                        calibration.distortion.size()));
  }
  CameraModel camera;
  camera.camera_matrix = calibration.camera_matrix;
  camera.distortion = cv::Vec<double, 5>::all(0.0);
  for (std::size_t i = 0; i < calibration.distortion.size(); ++i)
    camera.distortion[static_cast<int>(i)] = calibration.distortion[i];
  camera.image_size = calibration.image_size;
  camera.camera_in_table = calibration.camera_in_table.value_or(Pose{});
  return camera;
}

}  // namespace showme::video_synthesis
