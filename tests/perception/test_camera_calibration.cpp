// The camera calibration file: what cv::FileStorage writes reads back exactly, and every broken
// file is refused with its name and the key at fault.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

#include "showme/core/error.hpp"
#include "showme/perception/camera_calibration.hpp"

namespace showme::perception {
namespace {

class CameraCalibrationFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("showme_calibration_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path write(const std::string& text) const {
    const auto path = dir_ / "camera.yaml";
    std::ofstream(path) << text;
    return path;
  }

  // The message of the error reading `text`, or "" when it reads.
  std::string refusal(const std::string& text) const {
    try {
      (void)read_camera_calibration(write(text));
    } catch (const InvalidInputError& error) {
      return error.what();
    }
    return "";
  }

  std::filesystem::path dir_;
};

const char* const kCameraMatrix =
    "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 900., 0., 640., 0., 905., 360., 0., "
    "0., 1. ]\n";
const char* const kDistortion5 =
    "distortion_coefficients: !!opencv-matrix\n   rows: 5\n   cols: 1\n   dt: d\n   data: [ 0.1, -0.2, 0.001, 0.002, "
    "0.03 ]\n";
const char* const kImageSize = "image_width: 1280\nimage_height: 720\n";

TEST_F(CameraCalibrationFile, WrittenFileReadsBackExactlyWithEveryOptionalKey) {
  CameraCalibration calibration;
  calibration.camera_matrix = cv::Matx33d(910.25, 0.0, 641.5, 0.0, 908.75, 359.25, 0.0, 0.0, 1.0);
  calibration.distortion = {0.05, -0.1, 0.001, 0.002, 0.01, 0.0, 0.0, 0.003};
  calibration.image_size = cv::Size(1920, 1080);
  Pose camera_in_table;
  camera_in_table.position = Eigen::Vector3d(0.1, -0.2, 1.1);
  camera_in_table.orientation = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);
  calibration.camera_in_table = camera_in_table;
  calibration.reprojection_error_px = 0.21;
  const auto path = dir_ / "written.yaml";
  write_camera_calibration(calibration, path);

  std::ifstream file(path);
  std::string first_line;
  std::getline(file, first_line);
  EXPECT_EQ(first_line, "%YAML:1.0");

  const CameraCalibration read = read_camera_calibration(path);
  EXPECT_EQ(read.camera_matrix, calibration.camera_matrix);
  EXPECT_EQ(read.distortion, calibration.distortion);
  EXPECT_EQ(read.image_size, calibration.image_size);
  ASSERT_TRUE(read.camera_in_table.has_value());
  EXPECT_TRUE(read.camera_in_table->position.isApprox(camera_in_table.position));
  EXPECT_NEAR(read.camera_in_table->orientation.angularDistance(camera_in_table.orientation), 0.0, 1e-9);
  ASSERT_TRUE(read.reprojection_error_px.has_value());
  EXPECT_DOUBLE_EQ(*read.reprojection_error_px, 0.21);
}

TEST_F(CameraCalibrationFile, OpenCvSampleLayoutWithoutOptionalKeysReads) {
  const CameraCalibration read =
      read_camera_calibration(write(std::string("%YAML:1.0\n---\n") + kImageSize + kCameraMatrix + kDistortion5));
  EXPECT_DOUBLE_EQ(read.camera_matrix(1, 1), 905.0);
  EXPECT_EQ(read.distortion.size(), 5u);
  EXPECT_EQ(read.image_size, cv::Size(1280, 720));
  EXPECT_FALSE(read.camera_in_table.has_value());
  EXPECT_FALSE(read.reprojection_error_px.has_value());
}

TEST_F(CameraCalibrationFile, EachMissingKeyIsNamed) {
  const std::string header = "%YAML:1.0\n---\n";
  EXPECT_NE(refusal(header + kImageSize + kDistortion5).find("missing required key 'camera_matrix'"),
            std::string::npos);
  EXPECT_NE(refusal(header + kImageSize + kCameraMatrix).find("missing required key 'distortion_coefficients'"),
            std::string::npos);
  EXPECT_NE(refusal(header + "image_width: 1280\n" + kCameraMatrix + kDistortion5)
                .find("missing required key 'image_height'"),
            std::string::npos);
}

TEST_F(CameraCalibrationFile, MalformedValuesAreRefusedNamingTheKeyAndFile) {
  const std::string header = "%YAML:1.0\n---\n";
  const std::string two_by_two =
      "camera_matrix: !!opencv-matrix\n   rows: 2\n   cols: 2\n   dt: d\n   data: [ 900., 0., 0., 900. ]\n";
  const std::string negative_focal =
      "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ -900., 0., 640., 0., 900., 360., "
      "0., 0., 1. ]\n";
  const std::string three_terms =
      "distortion_coefficients: !!opencv-matrix\n   rows: 3\n   cols: 1\n   dt: d\n   data: [ 0.1, 0.2, 0.3 ]\n";
  const std::string not_rigid =
      "camera_in_table: !!opencv-matrix\n   rows: 4\n   cols: 4\n   dt: d\n"
      "   data: [ 2., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 1., 0., 0., 0., 1. ]\n";
  EXPECT_NE(refusal(header + kImageSize + two_by_two + kDistortion5).find("'camera_matrix' must be 3x3"),
            std::string::npos);
  EXPECT_NE(refusal(header + kImageSize + negative_focal + kDistortion5).find("positive focal lengths"),
            std::string::npos);
  EXPECT_NE(refusal(header + kImageSize + kCameraMatrix + three_terms).find("holds 3 numbers"), std::string::npos);
  EXPECT_NE(refusal(header + "image_width: 0\nimage_height: 720\n" + kCameraMatrix + kDistortion5).find("image size"),
            std::string::npos);
  EXPECT_NE(refusal(header + kImageSize + kCameraMatrix + kDistortion5 + not_rigid).find("rigid transform"),
            std::string::npos);
  const std::string message = refusal(header + kImageSize + two_by_two + kDistortion5);
  EXPECT_NE(message.find((dir_ / "camera.yaml").string()), std::string::npos) << message;
}

TEST_F(CameraCalibrationFile, MissingOrGarbageFilesAreRefusedNotCrashed) {
  try {
    (void)read_camera_calibration(dir_ / "absent.yaml");
    FAIL() << "no error";
  } catch (const InvalidInputError& error) {
    EXPECT_NE(std::string(error.what()).find("absent.yaml"), std::string::npos) << error.what();
  }
  EXPECT_FALSE(refusal("%YAML:1.0\n---\ncamera_matrix: [unclosed\n").empty());
  EXPECT_FALSE(refusal("").empty());
  EXPECT_FALSE(refusal(std::string("\x89PNG\r\n\x1a\n", 8)).empty());
}

// Found by fuzz_camera_calibration: a matrix header whose rows did not parse as a number made
// OpenCV allocate 48 GB before it looked at the data.
TEST_F(CameraCalibrationFile, MatrixHeaderClaimingAHugeMatrixIsRefusedBeforeAllocating) {
  const std::string not_a_number =
      "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: binary3\n   cols: 3\n   dt: d\n"
      "   data: [ 900., 0., 640., 0., 905., 360., 0., 0., 11. ]\n" +
      std::string(kImageSize) + kDistortion5;
  EXPECT_NE(refusal(not_a_number).find("'camera_matrix' must have 1 to 16 rows"), std::string::npos)
      << refusal(not_a_number);
  const std::string header = "%YAML:1.0\n---\n";
  const std::string huge =
      "camera_matrix: !!opencv-matrix\n   rows: 100000\n   cols: 100000\n   dt: d\n   data: [ 1. ]\n";
  EXPECT_NE(refusal(header + kImageSize + huge + kDistortion5).find("'camera_matrix' must have 1 to 16 rows"),
            std::string::npos);
  const std::string n_dimensional =
      "camera_matrix: !!opencv-nd-matrix\n   sizes: [ 3, 3, 100000 ]\n   dt: d\n   data: [ 1. ]\n";
  EXPECT_NE(
      refusal(header + kImageSize + n_dimensional + kDistortion5).find("'camera_matrix' is not an !!opencv-matrix"),
      std::string::npos);
  const std::string two_channels =
      "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: \"2d\"\n"
      "   data: [ 900., 0., 640., 0., 905., 360., 0., 0., 1., 0., 0., 0., 0., 0., 0., 0., 0., 0. ]\n";
  EXPECT_NE(refusal(header + kImageSize + two_channels + kDistortion5).find("must have one channel"), std::string::npos)
      << refusal(header + kImageSize + two_channels + kDistortion5);
}

// Found by fuzz_camera_calibration: NUL bytes in the text made OpenCV's XML parser dereference a
// null pointer.
TEST_F(CameraCalibrationFile, TextWithANulByteIsRefusedBeforeOpenCvParsesIt) {
  const std::string xml = std::string("<?xml version=") + std::string(82, '\0') +
                          "\"1.0\"?>\n<opencv_stora\"><rows>5</rows><cols>1</cols><dt>d</dt>\n<data>0.1 -0.2 0.001 "
                          "0.002 0.03</data></distortion_coeffici-ents>\n<image_width>1280</ima\n</opencv_storage>\n";
  EXPECT_NE(refusal(xml).find("byte 14 is NUL: not a text file"), std::string::npos) << refusal(xml);
}

// Found by fuzz_camera_calibration: XML cut short in an attribute made OpenCV's XML parser
// dereference a null pointer; only YAML is read since.
TEST_F(CameraCalibrationFile, XmlAndJsonAreRefusedBeforeOpenCvParsesThem) {
  const std::string cut_short =
      "<?xml version=\"1.0\"?>\n<opencv_storage>\n"
      "<camera_matrix type_id=\"opencv-matrix\"><rows>3</rows><cols>3</cols><dt>d</dt>\n"
      "<data>900. \xc9. 640. 0. 905. 360. 0. 0. 1.</data></camera_matrix>\n"
      "<distortion_coefficients type_id=\n";
  EXPECT_NE(refusal(cut_short).find("not a YAML camera calibration"), std::string::npos) << refusal(cut_short);
  EXPECT_NE(refusal("{\"image_width\": 1280}").find("not a YAML camera calibration"), std::string::npos);
  EXPECT_NE(refusal("camera_matrix: 1\n").find("not a YAML camera calibration"), std::string::npos);
  // cv::FileStorage skips a UTF-8 byte order mark, so the check does too.
  EXPECT_EQ(refusal("\xEF\xBB\xBF%YAML:1.0\n---\n" + std::string(kImageSize) + kCameraMatrix + kDistortion5), "");
}

// Found by fuzz_camera_calibration: an empty key made OpenCV's YAML parser throw
// std::length_error, which escaped as an exception that is not showme's (yaml-cpp reads the
// calibration since, and names the line).
TEST_F(CameraCalibrationFile, EmptyKeyIsRefused) {
  const std::string found =
      "%YAML:1.0\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   :l3 sco\n   dt: d\n"
      "   data: [ 900., 0., 640., 0., 905., 360., 0ht: 720\nreprojection_error: 0.25\n";
  EXPECT_NE(refusal(found).find("camera.yaml:5: illegal map value"), std::string::npos) << refusal(found);
}

// Found by fuzz_camera_calibration: OpenCV 4.6's YAML parser never returned on these 21 bytes,
// which is why the calibration is read with yaml-cpp.
TEST_F(CameraCalibrationFile, BytesThatHungOpenCvsParserAreRefused) {
  EXPECT_NE(refusal("%YAML:1.0\n s:0\na---\nb\n"), "");
}

// Found by fuzz_camera_calibration: a file whose top level is not a mapping made OpenCV assert
// (cv::Exception, not showme's error) at the first key looked up. yaml-cpp reads the first of
// them as a mapping with one odd key.
TEST_F(CameraCalibrationFile, TopLevelThatIsNotAMappingIsRefused) {
  const std::string found =
      "%YAML:1.0\n"
      "--camera_in_ta)le: !!opencv-matrix\n"
      "   rovs: 2\n"
      "   cols: 4\n"
      "   dcamera_matvixt: d\n"
      "   data: [ 1., 5., 0., 5.8594819860e-01, 0., -1., 0.,\n"
      "       3.7284346985314315e-01, 0., 0., -1., 1.4174343043417121e+00, 0.,\n"
      "       0., 0., 1. ]\n";
  EXPECT_NE(refusal(found).find(":2: unknown key '--camera_in_ta)le' (did you mean 'camera_in_table'?)"),
            std::string::npos)
      << refusal(found);
  EXPECT_NE(refusal("%YAML:1.0\n---\n- 1\n- 2\n").find("must be a mapping of keys"), std::string::npos);
  EXPECT_NE(refusal("%YAML:1.0\n---\n" + std::string(kImageSize) + kCameraMatrix + kDistortion5 +
                    "reprojection_error: .nan\n")
                .find("'reprojection_error' must be a finite number"),
            std::string::npos);
}

// The calibration parsed from memory is the one read from the file, and errors name the source.
TEST_F(CameraCalibrationFile, TextInMemoryParsesLikeTheFile) {
  const std::string text = std::string("%YAML:1.0\n---\n") + kImageSize + kCameraMatrix + kDistortion5;
  const CameraCalibration parsed = parse_camera_calibration(text, "inline");
  const CameraCalibration read = read_camera_calibration(write(text));
  EXPECT_EQ(parsed.camera_matrix, read.camera_matrix);
  EXPECT_EQ(parsed.distortion, read.distortion);
  EXPECT_EQ(parsed.image_size, read.image_size);
  try {
    (void)parse_camera_calibration(std::string("%YAML:1.0\n---\n") + kImageSize + kCameraMatrix, "inline");
    FAIL() << "no error";
  } catch (const InvalidInputError& error) {
    EXPECT_STREQ(error.what(), "inline:3: missing required key 'distortion_coefficients' in the camera calibration");
  }
}

TEST_F(CameraCalibrationFile, UnwritablePathIsAnOutputErrorNamingIt) {
  CameraCalibration calibration;
  calibration.distortion = {0, 0, 0, 0, 0};
  calibration.image_size = cv::Size(640, 480);
  const std::filesystem::path path = "/nonexistent-showme-dir/camera.yaml";
  try {
    write_camera_calibration(calibration, path);
    FAIL() << "no error";
  } catch (const OutputError& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace showme::perception
