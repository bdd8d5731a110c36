// libFuzzer harness for the camera calibration loader (cv::FileStorage YAML, XML or JSON read from
// memory): arbitrary bytes as a calibration file. A rejection is a showme::Error; anything else
// escaping (a cv::Exception included), a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include <opencv2/core/utils/logger.hpp>

#include "showme/core/error.hpp"
#include "showme/perception/camera_calibration.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // OpenCV logs every parse error it then throws; at millions of inputs that is only noise.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)showme::perception::parse_camera_calibration(std::string(reinterpret_cast<const char*>(data), size),
                                                       "fuzz.yaml");
  } catch (const showme::Error&) {}
  return 0;
}
