#include "showme/video_synthesis/detail/lighting.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>

namespace showme::video_synthesis::detail {

void lighting_gain(const LightingEffect& lighting, std::uint64_t seed, double t_s, cv::Size size, cv::Mat& gain) {
  constexpr double kTau = 2.0 * std::numbers::pi;
  constexpr int kCoarse = 8;  // light changes over hundreds of pixels
  // Phases from the seed alone: the light must drift smoothly from frame to frame.
  cv::RNG rng(seed ^ 0x5D1F7E3A9C4B2E61ULL);
  const double phase[4] = {rng.uniform(0.0, kTau), rng.uniform(0.0, kTau), rng.uniform(0.0, kTau),
                           rng.uniform(0.0, kTau)};
  const double global =
      1.0 + lighting.gain_amplitude * (0.7 * std::sin(kTau * t_s / lighting.gain_period_s + phase[0]) +
                                       0.3 * std::sin(kTau * t_s / (0.37 * lighting.gain_period_s) + phase[1]));
  const double cx = size.width * (0.5 + 0.42 * std::sin(kTau * t_s / lighting.shadow_period_s + phase[2]));
  const double cy = size.height * (0.5 + 0.38 * std::sin(kTau * t_s / (1.37 * lighting.shadow_period_s) + phase[3]));
  const double sx = 1.4 * lighting.shadow_radius_px;
  const double sy = lighting.shadow_radius_px;
  const cv::Size coarse_size((size.width + kCoarse - 1) / kCoarse + 1, (size.height + kCoarse - 1) / kCoarse + 1);
  cv::Mat coarse(coarse_size, CV_32F);
  for (int y = 0; y < coarse.rows; ++y) {
    auto* g = coarse.ptr<float>(y);
    const double dy = (y * kCoarse - cy) / sy;
    for (int x = 0; x < coarse.cols; ++x) {
      const double dx = (x * kCoarse - cx) / sx;
      g[x] = static_cast<float>(global * (1.0 - lighting.shadow_strength * std::exp(-0.5 * (dx * dx + dy * dy))));
    }
  }
  // Coarse sample i sits at pixel i * kCoarse: pixel x samples the coarse grid at x / kCoarse.
  const cv::Matx23d fine_to_coarse(1.0 / kCoarse, 0.0, 0.0, 0.0, 1.0 / kCoarse, 0.0);
  cv::warpAffine(coarse, gain, fine_to_coarse, size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
}

void apply_gain(cv::Mat& image, const cv::Mat& gain) {
  for (int y = 0; y < image.rows; ++y) {
    auto* pixel = image.ptr<float>(y);
    const auto* g = gain.ptr<float>(y);
    for (int x = 0; x < image.cols; ++x) {
      pixel[3 * x] *= g[x];
      pixel[3 * x + 1] *= g[x];
      pixel[3 * x + 2] *= g[x];
    }
  }
}

}  // namespace showme::video_synthesis::detail
