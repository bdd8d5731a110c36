// The table top as the camera sees it: low-contrast wood grain from seeded value noise, made once
// per renderer. Low contrast keeps the grain from looking like marker edges to a detector.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace showme::video_synthesis::detail {

// CV_32FC3, BGR grey levels 0..255.
[[nodiscard]] cv::Mat make_table_texture(cv::Size size, std::uint64_t seed);

}  // namespace showme::video_synthesis::detail
