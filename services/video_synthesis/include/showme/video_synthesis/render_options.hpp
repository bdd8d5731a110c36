// Everything that shapes a rendered demonstration besides its poses: the camera, the marker map,
// the appearance of the table and hands, and the image effects a real webcam adds, each seeded so
// that the same options always give the same pixels.
#pragma once

#include <cstdint>
#include <optional>

#include "showme/perception/marker_map.hpp"
#include "showme/video_synthesis/camera_model.hpp"

namespace showme::video_synthesis {

// Room light that drifts (a global gain, two slow sines) and a soft shadow (a person leaning over
// the table) that wanders across the image on a Lissajous path.
struct LightingEffect {
  bool enabled{true};
  double gain_amplitude{0.10};  // fraction of the mean brightness
  double gain_period_s{7.0};
  double shadow_strength{0.30};    // fraction of light removed at the shadow's centre
  double shadow_radius_px{240.0};  // standard deviation of its Gaussian fall-off
  double shadow_period_s{11.0};
};

// Each element is smeared along its own image-space velocity (central difference of its pose
// between neighbouring frames) by a line kernel of length speed × shutter; rotation is not
// blurred.
struct MotionBlurEffect {
  bool enabled{true};
  double shutter_fraction{0.5};  // exposure time as a fraction of the frame interval
  double max_length_px{60.0};
};

struct SensorNoiseEffect {
  bool enabled{true};
  double sigma{2.0};  // Gaussian, grey levels of 0..255, independent per pixel and channel
};

// All effects in one place. A video's codec compresses its frames anyway ('mp4v' or MJPG);
// frame_jpeg_quality adds the same kind of loss to frames rendered one by one.
struct RenderEffects {
  std::uint64_t seed{1};  // frame k of a video draws its randomness from (seed, k) only
  LightingEffect lighting;
  MotionBlurEffect motion_blur;
  SensorNoiseEffect sensor_noise;
  int frame_jpeg_quality{0};  // 1..100 to round-trip each rendered frame through JPEG; 0: off

  // A clean render: no lighting change, no blur, no noise, no compression.
  [[nodiscard]] static RenderEffects none();
};

struct RenderOptions {
  CameraModel camera{default_camera_model()};
  std::optional<perception::MarkerMap> marker_map;  // empty: perception::default_marker_map(scene)
  RenderEffects effects;
  double fps{30.0};             // frame k is at time k / fps
  std::uint64_t table_seed{7};  // wood texture
  bool draw_forearm{true};      // an arm leaves the wrist along the hand's -x, rising
  int quiet_zone_cells{1};      // white margin around each marker, in marker cells

  // Throws InvalidInputError naming the first unusable option.
  void validate() const;
};

}  // namespace showme::video_synthesis
