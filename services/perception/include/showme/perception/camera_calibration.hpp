// A camera's intrinsics in the YAML layout cv::FileStorage writes (the layout of OpenCV's own
// calibration samples), read by perception, written by `showme calibrate` and by the renderer,
// so a real webcam and a rendered one are described by the same file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "showme/core/pose.hpp"

namespace showme::perception {

struct CameraCalibration {
  cv::Matx33d camera_matrix = cv::Matx33d::eye();  // fx 0 cx; 0 fy cy; 0 0 1, pixels
  std::vector<double> distortion;                  // OpenCV's order; 4, 5, 8, 12 or 14 terms
  cv::Size image_size;
  // Where the camera hangs over the table (T_table_camera, metres), when it is known without a
  // reference marker: a rendered video's camera, or a camera fixed and measured once.
  std::optional<Pose> camera_in_table;
  // RMS reprojection error of the calibration that produced the file, when one did.
  std::optional<double> reprojection_error_px;
};

// Writes, with cv::FileStorage (so the file starts with "%YAML:1.0"):
//   camera_matrix:           3x3 !!opencv-matrix
//   distortion_coefficients: Nx1 !!opencv-matrix
//   image_width, image_height: int
//   camera_in_table:         4x4 !!opencv-matrix, homogeneous T_table_camera (only when known)
//   reprojection_error:      double, pixels (only when known)
// Throws OutputError naming the file when it cannot be written.
void write_camera_calibration(const CameraCalibration& calibration, const std::filesystem::path& path);

// Throws InvalidInputError naming the file and the missing or malformed key (or a file that is not
// cv::FileStorage YAML): a camera matrix that
// is not 3x3 with positive focal lengths, a distortion vector of a length OpenCV does not use, a
// non-positive image size, a camera_in_table that is not a rigid transform.
[[nodiscard]] CameraCalibration read_camera_calibration(const std::filesystem::path& path);

// The same checks on a file's text already in memory; errors name `source_name`. Only YAML is
// read (text starting with "%YAML"): OpenCV's XML reader crashes on malformed files.
[[nodiscard]] CameraCalibration parse_camera_calibration(const std::string& text, const std::string& source_name);

}  // namespace showme::perception
