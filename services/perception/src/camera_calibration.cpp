#include "showme/perception/camera_calibration.hpp"

#include <fmt/format.h>

#include <opencv2/core/persistence.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "showme/core/error.hpp"
#include "showme/core/text_file.hpp"

namespace showme::perception {
namespace {

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
constexpr std::string_view kYamlSignature = "%YAML";

// The largest matrix showme reads is camera_in_table (4x4) or 14 distortion terms.
constexpr int kMaxMatrixSide = 16;

bool is_distortion_length(std::size_t count) {
  return count == 4 || count == 5 || count == 8 || count == 12 || count == 14;
}

}  // namespace

void write_camera_calibration(const CameraCalibration& calibration, const std::filesystem::path& path) {
  try {
    cv::FileStorage storage(path.string(), cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!storage.isOpened()) throw OutputError(fmt::format("{}: cannot write the camera calibration", path.string()));
    storage << "camera_matrix" << cv::Mat(calibration.camera_matrix);
    storage << "distortion_coefficients" << cv::Mat(calibration.distortion, true);
    storage << "image_width" << calibration.image_size.width;
    storage << "image_height" << calibration.image_size.height;
    if (calibration.camera_in_table) {
      const Eigen::Matrix4d transform = calibration.camera_in_table->to_isometry().matrix();
      cv::Matx44d table_from_camera;
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) table_from_camera(r, c) = transform(r, c);
      }
      storage << "camera_in_table" << cv::Mat(table_from_camera);
    }
    if (calibration.reprojection_error_px) storage << "reprojection_error" << *calibration.reprojection_error_px;
    storage.release();
  } catch (const cv::Exception& error) {
    throw OutputError(fmt::format("{}: cannot write the camera calibration ({})", path.string(), error.msg));
  }
}

CameraCalibration parse_camera_calibration(const std::string& text, const std::string& source_name) {
  const auto fail = [&](const std::string& problem) {
    return InvalidInputError(fmt::format("{}: {}", source_name, problem));
  };
  // OpenCV refuses an empty buffer with an assertion rather than a parse error.
  if (text.empty()) throw fail("the camera calibration is empty");
  // OpenCV's parsers take a NUL byte for the end of their buffer, and its XML parser then
  // dereferences a null pointer (as it does on XML cut short): a calibration is YAML text, as
  // cv::FileStorage writes it, so anything else is refused before OpenCV parses it.
  if (const auto nul = text.find('\0'); nul != std::string::npos) {
    throw fail(fmt::format("byte {} is NUL: not a text file", nul));
  }
  const std::size_t start = text.starts_with(kUtf8Bom) ? kUtf8Bom.size() : 0;
  if (text.compare(start, kYamlSignature.size(), kYamlSignature) != 0) {
    throw fail("not a YAML camera calibration (it must start with cv::FileStorage's '%YAML:1.0')");
  }
  cv::FileStorage storage;
  try {
    storage.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const cv::Exception& error) {
    throw fail(fmt::format("not a camera calibration file ({})", error.msg));
  } catch (const std::length_error& error) {
    // OpenCV's YAML parser builds a string of negative length for an empty key ("   : 3"),
    // which throws this rather than a cv::Exception.
    throw fail(fmt::format("not a camera calibration file ({})", error.what()));
  }
  if (!storage.isOpened()) throw fail("cannot open the camera calibration");
  // Looking a key up in anything but a mapping is an assertion (cv::Exception) in OpenCV, and so
  // is asking for the root of a file that holds no document.
  cv::FileNode top;
  try {
    top = storage.root();
  } catch (const cv::Exception&) {
  }
  if (!top.isMap()) throw fail("the camera calibration must be a mapping of keys ('camera_matrix', ...)");
  const auto matrix = [&](const char* key) {
    const cv::FileNode node = top[key];
    if (node.empty()) throw fail(fmt::format("missing '{}'", key));
    // OpenCV allocates rows x cols before it counts the data, so a header claiming a huge (or an
    // n-dimensional) matrix would exhaust memory before the file is found wrong: bound it first.
    if (!node.isMap() || !node["sizes"].empty()) throw fail(fmt::format("'{}' is not an !!opencv-matrix", key));
    for (const char* side : {"rows", "cols"}) {
      const cv::FileNode count = node[side];
      if (!count.isInt() || static_cast<int>(count) < 1 || static_cast<int>(count) > kMaxMatrixSide) {
        throw fail(fmt::format("'{}' must have 1 to {} {}", key, kMaxMatrixSide, side));
      }
    }
    cv::Mat value;
    try {
      node >> value;
    } catch (const cv::Exception&) {
      throw fail(fmt::format("'{}' is not an !!opencv-matrix", key));
    }
    if (value.empty()) throw fail(fmt::format("missing '{}'", key));
    if (value.channels() != 1) throw fail(fmt::format("'{}' must have one channel (dt: d)", key));
    value.convertTo(value, CV_64F);
    for (auto it = value.begin<double>(); it != value.end<double>(); ++it) {
      if (!std::isfinite(*it)) throw fail(fmt::format("'{}' holds a value that is not finite", key));
    }
    return value;
  };

  CameraCalibration calibration;
  const cv::Mat k = matrix("camera_matrix");
  if (k.rows != 3 || k.cols != 3) throw fail("'camera_matrix' must be 3x3");
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) calibration.camera_matrix(r, c) = k.at<double>(r, c);
  }
  if (calibration.camera_matrix(0, 0) <= 0.0 || calibration.camera_matrix(1, 1) <= 0.0 ||
      calibration.camera_matrix(2, 2) != 1.0) {
    throw fail("'camera_matrix' must have positive focal lengths and a last row of 0 0 1");
  }
  const cv::Mat d = matrix("distortion_coefficients");
  if (!is_distortion_length(d.total())) {
    throw fail(fmt::format("'distortion_coefficients' holds {} numbers; OpenCV uses 4, 5, 8, 12 or 14", d.total()));
  }
  calibration.distortion.assign(d.begin<double>(), d.end<double>());

  for (const char* key : {"image_width", "image_height"}) {
    if (top[key].empty()) throw fail(fmt::format("missing '{}'", key));
    if (!top[key].isInt()) throw fail(fmt::format("'{}' must be an integer", key));
  }
  calibration.image_size = cv::Size(static_cast<int>(top["image_width"]), static_cast<int>(top["image_height"]));
  if (calibration.image_size.width <= 0 || calibration.image_size.height <= 0) throw fail("the image size must be positive");

  if (!top["camera_in_table"].empty()) {
    const cv::Mat t = matrix("camera_in_table");
    if (t.rows != 4 || t.cols != 4) throw fail("'camera_in_table' must be 4x4");
    Eigen::Matrix4d transform;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) transform(r, c) = t.at<double>(r, c);
    }
    const Eigen::Matrix3d rotation = transform.block<3, 3>(0, 0);
    if ((rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-4 || rotation.determinant() < 0.0) {
      throw fail("'camera_in_table' must be a rigid transform");
    }
    Eigen::Isometry3d isometry = Eigen::Isometry3d::Identity();
    // Re-orthonormalize: the file may carry rounded numbers.
    isometry.linear() = Eigen::Quaterniond(rotation).normalized().toRotationMatrix();
    isometry.translation() = transform.block<3, 1>(0, 3);
    calibration.camera_in_table = Pose::from_isometry(isometry);
  }
  if (!top["reprojection_error"].empty()) {
    if (!top["reprojection_error"].isReal() && !top["reprojection_error"].isInt()) {
      throw fail("'reprojection_error' must be a number");
    }
    const double error = static_cast<double>(top["reprojection_error"]);
    if (!std::isfinite(error) || error < 0.0) throw fail("'reprojection_error' must be a finite number of pixels, not negative");
    calibration.reprojection_error_px = error;
  }
  return calibration;
}

CameraCalibration read_camera_calibration(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InvalidInputError(fmt::format("{}: cannot open the camera calibration", path.string()));
  }
  return parse_camera_calibration(read_text_file(path, "camera calibration"), path.string());
}

}  // namespace showme::perception
