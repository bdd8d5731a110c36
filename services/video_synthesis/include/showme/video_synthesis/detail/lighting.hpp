// The light falling on the table in frame k: a slowly drifting gain times a soft wandering shadow,
// as one gain per pixel (computed coarse and upsampled: light varies slowly across the image).
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

#include "showme/video_synthesis/render_options.hpp"

namespace showme::video_synthesis::detail {

// CV_32FC1 gain for time t_s, into `gain` (its buffer reused when it already has the size: a
// video renders hundreds of these).
void lighting_gain(const LightingEffect& lighting, std::uint64_t seed, double t_s, cv::Size size, cv::Mat& gain);

// image (CV_32FC3) *= gain (CV_32FC1), in every channel.
void apply_gain(cv::Mat& image, const cv::Mat& gain);

}  // namespace showme::video_synthesis::detail
