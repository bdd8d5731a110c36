// The default camera and its calibration file: what cv::FileStorage reads back must be exactly
// what perception needs (same matrices, OpenCV's own keys).
#include <gtest/gtest.h>

#include <opencv2/core/persistence.hpp>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

#include "showme/core/error.hpp"
#include "showme/video_synthesis/camera_model.hpp"
#include "showme/video_synthesis/video_write_error.hpp"

namespace showme::video_synthesis {
namespace {

std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("showme_vs_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(CameraModel, DefaultLooksStraightDownFromOneMetreWithImageUpAlongTablePlusY) {
  const CameraModel camera = default_camera_model();
  EXPECT_EQ(camera.image_size, cv::Size(1280, 720));
  EXPECT_DOUBLE_EQ(camera.camera_matrix(0, 0), 900.0);
  EXPECT_DOUBLE_EQ(camera.camera_matrix(1, 1), 900.0);
  EXPECT_NEAR(camera.camera_matrix(0, 2), 640.0, 10.0);
  EXPECT_NEAR(camera.camera_matrix(1, 2), 360.0, 10.0);
  EXPECT_TRUE(camera.camera_in_table.position.isApprox(Eigen::Vector3d(0.0, 0.0, 1.0)));
  const Eigen::Matrix3d r = camera.camera_in_table.orientation.toRotationMatrix();
  EXPECT_TRUE((r * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitZ()));  // optical axis down
  EXPECT_TRUE((r * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitX()));   // image right = table +x
  EXPECT_TRUE((r * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitY()));  // image down = table -y
}

TEST(CameraModel, CalibrationReadsBackWithFileStorageToTheSameMatrices) {
  const auto dir = temp_dir("calibration");
  const auto path = dir / "camera.yaml";
  const CameraModel camera = default_camera_model();
  write_calibration(camera, path);

  std::ifstream file(path);
  std::string first_line;
  std::getline(file, first_line);
  EXPECT_EQ(first_line, "%YAML:1.0");

  cv::FileStorage storage(path.string(), cv::FileStorage::READ);
  ASSERT_TRUE(storage.isOpened());
  cv::Mat k;
  cv::Mat d;
  cv::Mat t;
  storage["camera_matrix"] >> k;
  storage["distortion_coefficients"] >> d;
  storage["camera_in_table"] >> t;
  EXPECT_EQ(static_cast<int>(storage["image_width"]), 1280);
  EXPECT_EQ(static_cast<int>(storage["image_height"]), 720);
  ASSERT_EQ(k.size(), cv::Size(3, 3));
  ASSERT_EQ(d.total(), 5u);
  ASSERT_EQ(t.size(), cv::Size(4, 4));
  EXPECT_EQ(cv::norm(k, cv::Mat(camera.camera_matrix), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(d.reshape(1, 5), cv::Mat(camera.distortion), cv::NORM_INF), 0.0);
  const Eigen::Matrix4d expected = camera.camera_in_table.to_isometry().matrix();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(t.at<double>(r, c), expected(r, c), 1e-12) << r << "," << c;
  }

  const CameraModel read = read_calibration(path);
  EXPECT_EQ(read.camera_matrix, camera.camera_matrix);
  EXPECT_EQ(read.distortion, camera.distortion);
  EXPECT_EQ(read.image_size, camera.image_size);
  EXPECT_TRUE(read.camera_in_table.position.isApprox(camera.camera_in_table.position));
  EXPECT_NEAR(read.camera_in_table.orientation.angularDistance(camera.camera_in_table.orientation), 0.0, 1e-9);
  std::filesystem::remove_all(dir);
}

TEST(CameraModel, UnwritableCalibrationNamesTheFile) {
  const std::filesystem::path path = "/nonexistent-showme-dir/camera.yaml";
  try {
    write_calibration(default_camera_model(), path);
    FAIL() << "no error";
  } catch (const VideoWriteError& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
}

TEST(CameraModel, CalibrationWithoutCameraMatrixIsRefusedNamingTheKey) {
  const auto dir = temp_dir("bad_calibration");
  const auto path = dir / "camera.yaml";
  std::ofstream(path) << "%YAML:1.0\n---\nimage_width: 1280\nimage_height: 720\n";
  try {
    (void)read_calibration(path);
    FAIL() << "no error";
  } catch (const InvalidInputError& error) {
    EXPECT_NE(std::string(error.what()).find("camera_matrix"), std::string::npos) << error.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace showme::video_synthesis
