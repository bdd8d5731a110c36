#include "showme/video_synthesis/render_options.hpp"

#include <fmt/format.h>

#include <cmath>

#include "showme/core/error.hpp"

namespace showme::video_synthesis {

RenderEffects RenderEffects::none() {
  RenderEffects effects;
  effects.lighting.enabled = false;
  effects.motion_blur.enabled = false;
  effects.sensor_noise.enabled = false;
  effects.frame_jpeg_quality = 0;
  return effects;
}

void RenderOptions::validate() const {
  const auto require = [](bool ok, const char* problem) {
    if (!ok) throw InvalidInputError(fmt::format("render options: {}", problem));
  };
  const auto finite = [](double v) { return std::isfinite(v); };
  require(camera.image_size.width > 0 && camera.image_size.height > 0, "the image size must be positive");
  require(finite(camera.camera_matrix(0, 0)) && camera.camera_matrix(0, 0) > 0.0 &&
              finite(camera.camera_matrix(1, 1)) && camera.camera_matrix(1, 1) > 0.0 &&
              finite(camera.camera_matrix(0, 2)) && finite(camera.camera_matrix(1, 2)),
          "the camera matrix needs positive finite focal lengths and a finite principal point");
  for (int i = 0; i < 5; ++i) require(finite(camera.distortion[i]), "the distortion coefficients must be finite");
  require(camera.camera_in_table.is_finite(), "camera_in_table must be finite");
  require(finite(fps) && fps > 0.0, "fps must be positive");
  require(quiet_zone_cells >= 0 && quiet_zone_cells <= 4, "quiet_zone_cells must be 0..4");
  const auto& e = effects;
  require(finite(e.lighting.gain_amplitude) && e.lighting.gain_amplitude >= 0.0 && e.lighting.gain_amplitude < 1.0,
          "lighting.gain_amplitude must be in [0, 1)");
  require(finite(e.lighting.shadow_strength) && e.lighting.shadow_strength >= 0.0 && e.lighting.shadow_strength < 1.0,
          "lighting.shadow_strength must be in [0, 1)");
  require(e.lighting.gain_period_s > 0.0 && e.lighting.shadow_period_s > 0.0 && e.lighting.shadow_radius_px > 0.0,
          "lighting periods and shadow radius must be positive");
  require(finite(e.motion_blur.shutter_fraction) && e.motion_blur.shutter_fraction >= 0.0 &&
              e.motion_blur.shutter_fraction <= 1.0,
          "motion_blur.shutter_fraction must be in [0, 1]");
  require(
      finite(e.motion_blur.max_length_px) && e.motion_blur.max_length_px >= 0.0 && e.motion_blur.max_length_px <= 500.0,
      "motion_blur.max_length_px must be in [0, 500]");
  require(finite(e.sensor_noise.sigma) && e.sensor_noise.sigma >= 0.0,
          "sensor_noise.sigma must be a non-negative number");
  require(e.frame_jpeg_quality >= 0 && e.frame_jpeg_quality <= 100, "frame_jpeg_quality must be 0 (off) or 1..100");
  if (marker_map) marker_map->validate();
}

}  // namespace showme::video_synthesis
