// `showme calibrate`: the camera's intrinsics from a video or images of the printed ChArUco
// board, written as the calibration YAML that `showme perceive` reads.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "board_options.hpp"
#include "commands.hpp"
#include "showme/core/error.hpp"
#include "showme/perception/camera_calibration.hpp"
#include "showme/perception/charuco_calibration.hpp"

namespace showme::cli {
namespace {

struct CalibrateOptions {
  std::string video;
  std::vector<std::string> images;
  int every{10};
  BoardOptions board;
  perception::CharucoCalibrationOptions calibration;
  std::string out;
};

// Above this the model is off somewhere: a board that is not flat, a scaled print, motion blur.
constexpr double kHighReprojectionErrorPx = 1.0;

bool is_image_file(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return extension == ".png" || extension == ".jpg" || extension == ".jpeg" || extension == ".bmp" ||
         extension == ".tif" || extension == ".tiff" || extension == ".pgm" || extension == ".ppm";
}

// Files as given; a directory stands for its image files in name order.
std::vector<std::filesystem::path> image_files(const std::vector<std::string>& arguments) {
  std::vector<std::filesystem::path> files;
  for (const auto& argument : arguments) {
    const std::filesystem::path path(argument);
    if (std::filesystem::is_directory(path)) {
      std::vector<std::filesystem::path> found;
      for (const auto& entry : std::filesystem::directory_iterator(path)) {
        if (entry.is_regular_file() && is_image_file(entry.path())) found.push_back(entry.path());
      }
      if (found.empty())
        throw InvalidInputError(fmt::format("{}: no image files (.png, .jpg, .bmp, .tif) in the directory", argument));
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (std::filesystem::is_regular_file(path)) {
      files.push_back(path);
    } else {
      throw InvalidInputError(fmt::format("{}: no such image or directory", argument));
    }
  }
  return files;
}

void add_images(perception::CharucoCalibrator& calibrator, const std::vector<std::string>& arguments) {
  for (const auto& file : image_files(arguments)) {
    const cv::Mat image = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
    if (image.empty()) throw InvalidInputError(fmt::format("{}: not an image OpenCV can read", file.string()));
    const auto& view = calibrator.add_view(image, file.filename().string());
    spdlog::debug("{}: {} markers, {} corners", view.source, view.markers, view.corners);
  }
}

void add_video_frames(perception::CharucoCalibrator& calibrator, const std::string& video, int every) {
  cv::VideoCapture capture(video);
  if (!capture.isOpened()) throw InvalidInputError(fmt::format("{}: cannot open the video", video));
  cv::Mat frame;
  int index = 0;
  for (;; ++index) {
    if (index % every != 0) {
      // grab() skips the conversion to an image that read() would make of a frame not used.
      if (!capture.grab()) break;
      continue;
    }
    if (!capture.read(frame)) break;
    const auto& view = calibrator.add_view(frame, fmt::format("frame {}", index));
    spdlog::debug("{}: {} markers, {} corners", view.source, view.markers, view.corners);
  }
  if (index == 0) throw InvalidInputError(fmt::format("{}: the video has no frame", video));
  spdlog::info("{}: {} frames, one in {} taken: {} views", video, index, every, calibrator.views().size());
}

void print_report(const perception::CharucoCalibrationResult& result) {
  fmt::print("{:<28} {:>7} {:>7}  {:<20} {:>8}\n", "view", "markers", "corners", "status", "rms px");
  std::map<std::string, int> rejected;
  for (const auto& view : result.views) {
    fmt::print("{:<28} {:>7} {:>7}  {:<20} {:>8}\n", view.source, view.markers, view.corners, to_string(view.status),
               view.rms_px ? fmt::format("{:.3f}", *view.rms_px) : "");
    if (view.status != perception::ViewStatus::used) ++rejected[to_string(view.status)];
  }
  std::string reasons;
  for (const auto& [reason, count] : rejected)
    reasons += fmt::format("{}{} {}", reasons.empty() ? "" : ", ", count, reason);
  fmt::print("views used: {} of {}{}\n", result.views_used(), result.views.size(),
             reasons.empty() ? "" : fmt::format(" (not used: {})", reasons));
  fmt::print("reprojection error: {:.3f} px RMS\n", result.rms_px);
  const auto& k = result.calibration.camera_matrix;
  const auto& sigma = result.intrinsics_std_dev;
  fmt::print("fx {:.2f} ± {:.2f}  fy {:.2f} ± {:.2f}  cx {:.2f} ± {:.2f}  cy {:.2f} ± {:.2f} px ({}x{})\n", k(0, 0),
             sigma[0], k(1, 1), sigma[1], k(0, 2), sigma[2], k(1, 2), sigma[3], result.calibration.image_size.width,
             result.calibration.image_size.height);
  std::string distortion;
  for (const double d : result.calibration.distortion) distortion += fmt::format(" {:.5f}", d);
  fmt::print("distortion (k1 k2 p1 p2 k3):{}\n", distortion);
}

int run_calibrate(const CalibrateOptions& options) {
  if (options.video.empty() == options.images.empty()) {
    throw InvalidInputError("give the board's views as --video FILE or as --images DIR|FILE..., one of the two");
  }
  perception::CharucoCalibrator calibrator(board_from(options.board), options.calibration);
  if (!options.video.empty()) {
    add_video_frames(calibrator, options.video, options.every);
  } else {
    add_images(calibrator, options.images);
  }
  const auto result = calibrator.calibrate();
  print_report(result);
  if (result.rms_px > kHighReprojectionErrorPx) {
    spdlog::warn(
        "a reprojection error of {:.2f} px is high (expect under 0.5 px): check that the board is flat, in focus and "
        "not blurred by motion, and that the board options match the print",
        result.rms_px);
  }
  const std::filesystem::path out(options.out);
  std::error_code error;
  if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path(), error);
  if (error)
    throw OutputError(fmt::format("{}: cannot create the directory ({})", out.parent_path().string(), error.message()));
  perception::write_camera_calibration(result.calibration, out);
  fmt::print("wrote {}\n", out.string());
  return EXIT_SUCCESS;
}

}  // namespace

void add_calibrate_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<CalibrateOptions>();
  CLI::App* command = app.add_subcommand(
      "calibrate",
      "Camera intrinsics from a video or images of the ChArUco board (print it with showme markers --board)");
  command->add_option("--video", options->video, "Video of the board moved in front of the fixed camera")
      ->check(CLI::ExistingFile);
  command->add_option("--images", options->images, "Images of the board, or directories of them (name order)")
      ->expected(1, -1)
      ->check(CLI::ExistingPath);
  command->add_option("--every", options->every, "With --video: take every Nth frame")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--board", options->board.file,
                   "Board YAML written by showme markers --board (instead of the options)")
      ->check(CLI::ExistingFile);
  add_board_options(*command, options->board);
  auto& calibration = options->calibration;
  command->add_option("--min-corners", calibration.min_corners_per_view, "Board corners a view needs to be used")
      ->capture_default_str();
  command->add_option("--min-views", calibration.min_views, "Usable views the calibration needs")
      ->capture_default_str();
  command->add_option("--max-views", calibration.max_views, "Most views solved with, thinned evenly (0: all)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  command->add_option("--out", options->out, "Calibration YAML to write (cv::FileStorage layout)")->required();
  command->callback([&action, options] { action = [options] { return run_calibrate(*options); }; });
}

}  // namespace showme::cli
