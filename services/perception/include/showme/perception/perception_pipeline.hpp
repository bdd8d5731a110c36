// Perception as one object: video frames in, the pose stream's FramePoses out (docs/formats.md), with a
// report of what was seen. `showme perceive` and the DDS perception service both run it.
//
//   auto source = perception::VideoSource::open_file("demo.mp4");
//   perception::PerceptionPipeline pipeline(read_camera_calibration(calib), read_marker_map(markers), {});
//   while (auto frame = source.next()) publish(pipeline.perceive(*frame));
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "showme/core/element_poses.hpp"
#include "showme/perception/camera_calibration.hpp"
#include "showme/perception/element_pose_estimator.hpp"
#include "showme/perception/marker_detector.hpp"
#include "showme/perception/marker_map.hpp"
#include "showme/perception/video_source.hpp"

namespace showme::perception {

// One-euro filter (Casiez et al., CHI 2012) per element on position and orientation: a low-pass
// whose cut-off rises with the filtered speed, so a still marker's jitter is smoothed hard and a
// moving one lags little (at speed v the lag tends to 1 / (2 pi beta) metres, 3 mm at the
// defaults). It only ever changes the pose of a row that was detected; after a gap longer than
// max_gap_frames the element starts afresh. Off by default: the analysis does its own smoothing.
struct TemporalFilterOptions {
  bool enabled{false};
  double min_cutoff_hz{1.0};         // cut-off at rest: lower is smoother and lags more
  double position_beta{50.0};        // cut-off grows by this many Hz per m/s
  double orientation_beta{5.0};      // ... and by this many Hz per rad/s
  double derivative_cutoff_hz{1.0};  // of the speed that drives the cut-off
  int max_gap_frames{3};
};

struct PerceptionOptions {
  MarkerDetectorOptions detector;
  EstimatorOptions estimator;
  TemporalFilterOptions filter;
  std::string demonstration;  // copied into every FramePoses
};

struct PerceptionReport {
  std::int64_t frames{0};
  std::map<int, std::int64_t> detections_per_id;           // frames in which each known id was detected
  std::map<std::string, std::int64_t> frames_per_element;  // frames in which each element got a pose
  std::map<int, std::int64_t> unknown_ids;                 // id not in the map -> frames it was seen in
  std::int64_t frames_without_table_reference{0};          // the map has a reference, not seen this frame
  std::int64_t frames_without_table_frame{0};              // frames that got no poses at all for it
  std::int64_t duplicate_detections{0};                    // an id seen twice in one frame (dropped)
  std::int64_t unfitted_detections{0};                     // edges did not fit (partly covered; dropped)
  std::int64_t rejected_poses{0};                          // dropped for their reprojection error
  std::string table_frame;                                 // where the poses are: "reference marker", ...
};

class PerceptionPipeline {
 public:
  // Throws InvalidInputError for a map that does not validate or options that cannot be used.
  PerceptionPipeline(CameraCalibration calibration, MarkerMap map, PerceptionOptions options = {});
  ~PerceptionPipeline();
  PerceptionPipeline(PerceptionPipeline&&) noexcept;
  PerceptionPipeline& operator=(PerceptionPipeline&&) noexcept;
  PerceptionPipeline(const PerceptionPipeline&) = delete;
  PerceptionPipeline& operator=(const PerceptionPipeline&) = delete;

  // frame = video.index, time_s = video.time_s; one element per element of the map that was seen,
  // in map order; elements not seen are absent, never invented. Throws InvalidInputError when the
  // image's size is not the calibration's. An id outside the map is logged once (spdlog warning).
  [[nodiscard]] FramePoses perceive(const VideoFrame& video);

  [[nodiscard]] PerceptionReport report() const;

  // The last perceive()'s detections and table frame, for drawing a debug video.
  [[nodiscard]] const std::vector<MarkerDetection>& last_detections() const;
  [[nodiscard]] std::optional<Pose> table_from_camera() const;
  [[nodiscard]] const CameraCalibration& calibration() const;
  [[nodiscard]] const MarkerMap& marker_map() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace showme::perception
