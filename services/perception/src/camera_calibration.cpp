#include "showme/perception/camera_calibration.hpp"

#include <fmt/format.h>

#include <yaml-cpp/yaml.h>
#include <opencv2/core/persistence.hpp>

#include <cmath>
#include <string>
#include <string_view>

#include "showme/core/error.hpp"
#include "showme/core/text_file.hpp"
#include "showme/core/yaml_reader.hpp"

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
  if (text.empty()) throw fail("the camera calibration is empty");
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw fail(fmt::format("byte {} is NUL: not a text file", nul));
  // Read with yaml-cpp, not cv::FileStorage: fuzzing found OpenCV 4.6's parsers dereferencing
  // null pointers, allocating what a header claims and looping forever on a few bytes, while
  // yaml-cpp is the parser every other file of showme goes through. The file is what
  // cv::FileStorage writes; its first line, "%YAML:1.0", is no YAML 1.2 directive and is dropped
  // (kept as an empty line, so line numbers stay the file's).
  std::string body = text.starts_with(kUtf8Bom) ? text.substr(kUtf8Bom.size()) : text;
  if (!body.starts_with(kYamlSignature)) {
    throw fail("not a YAML camera calibration (it must start with cv::FileStorage's '%YAML:1.0')");
  }
  const auto first_line_end = body.find('\n');
  body = first_line_end == std::string::npos ? std::string() : body.substr(first_line_end);

  const YamlReader reader(source_name);
  try {
    const YAML::Node top = reader.load(body);
    if (!top.IsMap()) throw fail("the camera calibration must be a mapping of keys ('camera_matrix', ...)");
    reader.expect_keys(top, {"camera_matrix", "distortion_coefficients", "image_width", "image_height",
                             "camera_in_table", "reprojection_error"});
    // An !!opencv-matrix: rows, cols, dt and its data row by row.
    const auto matrix = [&](const char* key) {
      const YAML::Node node = reader.require(top, key, "the camera calibration");
      if (!node.IsMap() || !node["rows"] || !node["cols"] || !node["data"])
        throw fail(fmt::format("'{}' is not an !!opencv-matrix", key));
      reader.expect_keys(node, {"rows", "cols", "dt", "data"});
      int sides[2] = {0, 0};
      for (int i = 0; i < 2; ++i) {
        const char* side = i == 0 ? "rows" : "cols";
        int count = 0;
        if (!node[side].IsScalar() || !YAML::convert<int>::decode(node[side], count) || count < 1 ||
            count > kMaxMatrixSide) {
          throw fail(fmt::format("'{}' must have 1 to {} {}", key, kMaxMatrixSide, side));
        }
        sides[i] = count;
      }
      // One channel of any depth (u, c, w, s, i, f, d); "2d" and the like are images, not matrices.
      if (const YAML::Node depth = node["dt"]) {
        const std::string code = depth.IsScalar() ? depth.Scalar() : std::string();
        if (code.size() != 1 || std::string_view("ucwsifd").find(code[0]) == std::string_view::npos) {
          throw fail(fmt::format("'{}' must have one channel (dt: d)", key));
        }
      }
      const YAML::Node data = node["data"];
      const auto expected = static_cast<std::size_t>(sides[0] * sides[1]);
      if (!data.IsSequence() || data.size() != expected) {
        throw fail(fmt::format("'{}' must hold {} numbers ({} x {})", key, expected, sides[0], sides[1]));
      }
      cv::Mat value(sides[0], sides[1], CV_64F);
      for (std::size_t i = 0; i < expected; ++i) {
        double number = 0.0;
        if (!data[i].IsScalar() || !YAML::convert<double>::decode(data[i], number) || !std::isfinite(number)) {
          throw fail(fmt::format("'{}' holds a value that is not a finite number", key));
        }
        value.at<double>(static_cast<int>(i) / sides[1], static_cast<int>(i) % sides[1]) = number;
      }
      return value;
    };
    const auto integer = [&](const char* key) {
      const YAML::Node node = reader.require(top, key, "the camera calibration");
      int value = 0;
      if (!node.IsScalar() || !YAML::convert<int>::decode(node, value))
        throw fail(fmt::format("'{}' must be an integer", key));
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

    calibration.image_size = cv::Size(integer("image_width"), integer("image_height"));
    if (calibration.image_size.width <= 0 || calibration.image_size.height <= 0)
      throw fail("the image size must be positive");

    if (top["camera_in_table"]) {
      const cv::Mat t = matrix("camera_in_table");
      if (t.rows != 4 || t.cols != 4) throw fail("'camera_in_table' must be 4x4");
      Eigen::Matrix4d transform;
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) transform(r, c) = t.at<double>(r, c);
      }
      const Eigen::Matrix3d rotation = transform.block<3, 3>(0, 0);
      if ((rotation * rotation.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-4 ||
          rotation.determinant() < 0.0) {
        throw fail("'camera_in_table' must be a rigid transform");
      }
      Eigen::Isometry3d isometry = Eigen::Isometry3d::Identity();
      // Re-orthonormalize: the file may carry rounded numbers.
      isometry.linear() = Eigen::Quaterniond(rotation).normalized().toRotationMatrix();
      isometry.translation() = transform.block<3, 1>(0, 3);
      calibration.camera_in_table = Pose::from_isometry(isometry);
    }
    if (const YAML::Node node = top["reprojection_error"]) {
      double error = 0.0;
      if (!node.IsScalar() || !YAML::convert<double>::decode(node, error))
        throw fail("'reprojection_error' must be a number");
      if (!std::isfinite(error) || error < 0.0)
        throw fail("'reprojection_error' must be a finite number of pixels, not negative");
      calibration.reprojection_error_px = error;
    }
    return calibration;
  } catch (const YAML::Exception& error) {
    throw fail(fmt::format("line {}: {}", error.mark.line + 1, error.msg));
  }
}

CameraCalibration read_camera_calibration(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InvalidInputError(fmt::format("{}: cannot open the camera calibration", path.string()));
  }
  return parse_camera_calibration(read_text_file(path, "camera calibration"), path.string());
}

}  // namespace showme::perception
