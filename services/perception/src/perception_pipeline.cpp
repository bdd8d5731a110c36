#include "showme/perception/perception_pipeline.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <set>
#include <unordered_map>

#include "showme/core/error.hpp"
#include "showme/perception/detail/pose_filter.hpp"

namespace showme::perception {
namespace {

void validate(const TemporalFilterOptions& filter) {
  if (!(filter.min_cutoff_hz > 0.0) || !(filter.position_beta >= 0.0) || !(filter.orientation_beta >= 0.0) ||
      !(filter.derivative_cutoff_hz > 0.0) || filter.max_gap_frames < 0) {
    throw InvalidInputError(
        fmt::format("temporal filter: min cut-off {} Hz and derivative cut-off {} Hz must be positive, betas {} "
                    "and {} and max gap {} frames not negative",
                    filter.min_cutoff_hz, filter.derivative_cutoff_hz, filter.position_beta, filter.orientation_beta,
                    filter.max_gap_frames));
  }
}

}  // namespace

struct PerceptionPipeline::Impl {
  Impl(CameraCalibration calibration, MarkerMap map, const PerceptionOptions& perception_options)
      : options(perception_options),
        detector(map.dictionary, perception_options.detector, calibration),
        estimator(std::move(calibration), std::move(map), perception_options.estimator) {
    validate(options.filter);
    for (const auto& marker : estimator.marker_map().markers) {
      report.detections_per_id[marker.id] = 0;
      report.frames_per_element[marker.element] = 0;
    }
    if (const auto& reference = estimator.marker_map().table_reference) report.detections_per_id[reference->id] = 0;
    report.table_frame = estimator.table_frame_description();
  }

  PerceptionOptions options;
  MarkerDetector detector;
  ElementPoseEstimator estimator;
  PerceptionReport report;
  std::vector<MarkerDetection> last_detections;
  std::unordered_map<std::string, detail::PoseFilter> filters;
};

PerceptionPipeline::PerceptionPipeline(CameraCalibration calibration, MarkerMap map, PerceptionOptions options)
    : impl_(std::make_unique<Impl>(std::move(calibration), std::move(map), options)) {}

PerceptionPipeline::~PerceptionPipeline() = default;
PerceptionPipeline::PerceptionPipeline(PerceptionPipeline&&) noexcept = default;
PerceptionPipeline& PerceptionPipeline::operator=(PerceptionPipeline&&) noexcept = default;

FramePoses PerceptionPipeline::perceive(const VideoFrame& video) {
  Impl& impl = *impl_;
  const cv::Size expected = impl.estimator.calibration().image_size;
  if (video.image.size() != expected) {
    // Intrinsics belong to one resolution: scaled frames would give every pose the wrong scale.
    throw InvalidInputError(fmt::format("frame {} is {}x{} pixels, the camera calibration is for {}x{}", video.index,
                                        video.image.cols, video.image.rows, expected.width, expected.height));
  }
  std::vector<MarkerDetection> unfitted;
  impl.last_detections = impl.detector.detect(video.image, &unfitted);
  const EstimatorResult result = impl.estimator.estimate(impl.last_detections);

  PerceptionReport& report = impl.report;
  ++report.frames;
  std::set<int> ids_this_frame;
  for (const MarkerDetection& detection : impl.last_detections) ids_this_frame.insert(detection.id);
  for (const int id : ids_this_frame) {
    if (const auto known = report.detections_per_id.find(id); known != report.detections_per_id.end()) ++known->second;
  }
  for (const int id : std::set<int>(result.unknown_ids.begin(), result.unknown_ids.end())) {
    if (report.unknown_ids[id]++ == 0) {
      spdlog::warn("marker id {} is not in the marker map: ignored (frame {}; counted in the report)", id, video.index);
    }
  }
  if (!result.duplicate_ids.empty() && report.duplicate_detections == 0) {
    spdlog::warn("marker id {} seen twice in frame {}: both dropped (reported once; counted in the report)",
                 result.duplicate_ids.front(), video.index);
  }
  report.duplicate_detections += static_cast<std::int64_t>(result.duplicate_ids.size());
  report.rejected_poses += result.rejected;
  report.unfitted_detections += static_cast<std::int64_t>(unfitted.size());
  if (impl.estimator.marker_map().table_reference && !result.reference_seen) ++report.frames_without_table_reference;
  if (!result.table_frame_known) ++report.frames_without_table_frame;
  report.table_frame = impl.estimator.table_frame_description();

  FramePoses poses;
  poses.demonstration = impl.options.demonstration;
  poses.frame = static_cast<std::uint64_t>(video.index);
  poses.time_s = video.time_s;
  for (const ElementPose& element : result.elements) {
    ++report.frames_per_element[element.name];
    ElementPose out = element;
    if (impl.options.filter.enabled) {
      auto filter = impl.filters.try_emplace(element.name, impl.options.filter).first;
      out.pose = filter->second.filter(element.pose, video.index, video.time_s);
    }
    poses.elements.push_back(std::move(out));
  }
  return poses;
}

PerceptionReport PerceptionPipeline::report() const { return impl_->report; }
const std::vector<MarkerDetection>& PerceptionPipeline::last_detections() const { return impl_->last_detections; }
std::optional<Pose> PerceptionPipeline::table_from_camera() const { return impl_->estimator.table_from_camera(); }
const CameraCalibration& PerceptionPipeline::calibration() const { return impl_->estimator.calibration(); }
const MarkerMap& PerceptionPipeline::marker_map() const { return impl_->estimator.marker_map(); }

}  // namespace showme::perception
