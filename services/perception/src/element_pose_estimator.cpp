#include "showme/perception/element_pose_estimator.hpp"

#include <fmt/format.h>
#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "showme/core/error.hpp"
#include "showme/perception/detail/cv_pose.hpp"

namespace showme::perception {
namespace {

// A pose chosen by the tabletop prior is given up for the other IPPE solution only when it also
// reprojects worse by this much: below it, the two are the same to the camera's noise.
constexpr double kAmbiguityMarginPx = 0.5;
// Weights 1/(error² + floor²) of the weighted average: a marker that happens to reproject
// perfectly does not take all the weight.
constexpr double kErrorFloorPx = 0.05;
// Inliers of the reference sightings: within 3x the median deviation, but never closer than this.
constexpr double kMinInlierDistance = 0.001;                        // metres
constexpr double kMinInlierAngle = 0.5 * std::numbers::pi / 180.0;  // radians

struct MarkerSolution {
  Pose camera_from_marker;
  double error_px{0.0};
};

std::array<cv::Point3d, 4> square_corners(double side) {
  const double h = side / 2.0;
  return {cv::Point3d(-h, h, 0.0), cv::Point3d(h, h, 0.0), cv::Point3d(h, -h, 0.0), cv::Point3d(-h, -h, 0.0)};
}

cv::Point3d to_cv(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d to_eigen(const cv::Point3d& p) { return {p.x, p.y, p.z}; }

double median_of(std::vector<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// Sign-aligned, normalized weighted sum: the mean of rotations a few degrees apart (exact to
// second order in their spread, far below any measurement here).
Eigen::Quaterniond mean_orientation(const std::vector<Eigen::Quaterniond>& orientations,
                                    const std::vector<double>& weights) {
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  const Eigen::Vector4d first = orientations.front().coeffs();
  for (std::size_t i = 0; i < orientations.size(); ++i) {
    Eigen::Vector4d q = orientations[i].coeffs();
    if (q.dot(first) < 0.0) q = -q;
    sum += weights[i] * q;
  }
  Eigen::Quaterniond mean;
  mean.coeffs() = sum.normalized();
  return mean;
}

}  // namespace

struct ElementPoseEstimator::Impl {
  CameraCalibration calibration;
  MarkerMap map;
  EstimatorOptions options;
  cv::Mat camera_matrix;
  cv::Mat distortion;
  std::unordered_map<int, std::size_t> placement_of_id;  // id -> index into map.markers
  std::vector<std::string> elements;                     // map order, each once
  std::vector<std::vector<std::size_t>> placements_of_element;
  std::vector<Pose> sightings;  // ring buffer of T_table_camera from the reference, at most table_window
  std::size_t next_sighting{0};
  std::optional<Pose> reference_estimate;

  [[nodiscard]] std::optional<Pose> table_from_camera() const {
    switch (options.table_frame) {
      case TableFrameSource::camera:
        return Pose{};
      case TableFrameSource::calibration:
        return calibration.camera_in_table;
      case TableFrameSource::reference_marker:
        return reference_estimate;
      case TableFrameSource::automatic:
        if (reference_estimate) return reference_estimate;
        if (calibration.camera_in_table) return calibration.camera_in_table;
        if (map.table_reference) return std::nullopt;  // until the reference is seen
        return Pose{};
    }
    return std::nullopt;
  }

  // The table's up axis in the camera frame: the prior of the IPPE choice. Before the table is
  // known, the camera's -z: a camera looking down at a table sees its top faces head on.
  [[nodiscard]] Eigen::Vector3d up_in_camera() const {
    std::optional<Pose> table = table_from_camera();
    if (options.table_frame == TableFrameSource::camera) table = calibration.camera_in_table;
    if (!table) return -Eigen::Vector3d::UnitZ();
    return table->orientation.conjugate() * Eigen::Vector3d::UnitZ();
  }

  [[nodiscard]] std::optional<MarkerSolution> solve_marker(const MarkerDetection& detection, double side,
                                                           const Eigen::Vector3d& up) const {
    const auto object = square_corners(side);
    std::vector<cv::Point2d> image(detection.corners.begin(), detection.corners.end());
    std::vector<cv::Mat> rvecs;
    std::vector<cv::Mat> tvecs;
    cv::Mat errors;
    int solutions = 0;
    try {
      solutions =
          cv::solvePnPGeneric(std::vector<cv::Point3d>(object.begin(), object.end()), image, camera_matrix, distortion,
                              rvecs, tvecs, false, cv::SOLVEPNP_IPPE_SQUARE, cv::noArray(), cv::noArray(), errors);
    } catch (const cv::Exception&) {
      return std::nullopt;  // a degenerate quadrilateral: no pose, not a crash
    }
    std::vector<MarkerSolution> candidates;
    for (int i = 0; i < solutions; ++i) {
      const Pose pose = detail::pose_from_rvec_tvec(cv::Vec3d(rvecs[static_cast<std::size_t>(i)]),
                                                    cv::Vec3d(tvecs[static_cast<std::size_t>(i)]));
      if (!pose.is_finite() || pose.position.z() <= 0.0) continue;
      candidates.push_back({pose, errors.at<double>(i)});
    }
    if (candidates.empty()) return std::nullopt;
    std::sort(candidates.begin(), candidates.end(),
              [](const auto& a, const auto& b) { return a.error_px < b.error_px; });
    if (candidates.size() == 1) return candidates.front();
    const auto facing = [&up](const MarkerSolution& s) {
      return (s.camera_from_marker.orientation * Eigen::Vector3d::UnitZ()).dot(up);
    };
    const MarkerSolution& best = candidates[0];
    const MarkerSolution& other = candidates[1];
    if (facing(best) >= facing(other)) return best;
    // The other faces up better: it wins unless it is clearly the worse fit.
    const bool clearly_worse =
        other.error_px > options.ambiguity_ratio * best.error_px && other.error_px > best.error_px + kAmbiguityMarginPx;
    return clearly_worse ? best : other;
  }

  void add_reference_sighting(const Pose& sighting) {
    const auto window = static_cast<std::size_t>(options.table_window);
    if (sightings.size() < window) {
      sightings.push_back(sighting);
    } else {
      sightings[next_sighting] = sighting;
      next_sighting = (next_sighting + 1) % window;
    }
    // Median position, then the mean of the inliers around it; the same for orientations around
    // the most central sighting.
    Eigen::Vector3d median;
    for (int axis = 0; axis < 3; ++axis) {
      std::vector<double> values;
      values.reserve(sightings.size());
      for (const Pose& s : sightings) values.push_back(s.position[axis]);
      median[axis] = median_of(std::move(values));
    }
    std::vector<double> distances;
    distances.reserve(sightings.size());
    for (const Pose& s : sightings) distances.push_back((s.position - median).norm());
    const double distance_limit = std::max(3.0 * median_of(distances), kMinInlierDistance);
    const auto central =
        static_cast<std::size_t>(std::min_element(distances.begin(), distances.end()) - distances.begin());
    const Eigen::Quaterniond centre = sightings[central].orientation;
    std::vector<double> angles;
    angles.reserve(sightings.size());
    for (const Pose& s : sightings) angles.push_back(s.orientation.angularDistance(centre));
    const double angle_limit = std::max(3.0 * median_of(angles), kMinInlierAngle);

    Eigen::Vector3d position_sum = Eigen::Vector3d::Zero();
    std::vector<Eigen::Quaterniond> orientations;
    for (std::size_t i = 0; i < sightings.size(); ++i) {
      if (distances[i] > distance_limit || angles[i] > angle_limit) continue;
      position_sum += sightings[i].position;
      orientations.push_back(sightings[i].orientation);
    }
    if (orientations.empty()) {  // cannot happen (the central one is an inlier), but stay defined
      reference_estimate = sightings[central];
      return;
    }
    Pose estimate;
    estimate.position = position_sum / static_cast<double>(orientations.size());
    estimate.orientation = mean_orientation(orientations, std::vector<double>(orientations.size(), 1.0));
    reference_estimate = estimate;
  }

  // The element's markers seen here -> its pose in the camera frame.
  [[nodiscard]] std::optional<ElementObservation> observe(
      const std::string& element, const std::vector<std::pair<const MarkerDetection*, const MarkerPlacement*>>& seen,
      const Eigen::Vector3d& up) const {
    std::vector<MarkerSolution> solutions;
    std::vector<std::size_t> solved;
    for (std::size_t i = 0; i < seen.size(); ++i) {
      if (auto solution = solve_marker(*seen[i].first, seen[i].second->side, up)) {
        solutions.push_back(*solution);
        solved.push_back(i);
      }
    }
    if (solutions.empty()) return std::nullopt;
    const auto element_of = [&](std::size_t k) {
      return solutions[k].camera_from_marker * seen[solved[k]].second->element_from_marker.inverse();
    };
    std::size_t best = 0;
    for (std::size_t k = 1; k < solutions.size(); ++k) {
      if (solutions[k].error_px < solutions[best].error_px) best = k;
    }
    ElementObservation observation;
    observation.element = element;
    observation.markers = static_cast<int>(solutions.size());
    if (solutions.size() == 1) {
      observation.camera_from_element = element_of(0);
      observation.reprojection_error_px = solutions[0].error_px;
      return observation;
    }
    if (options.fusion == MarkerFusion::weighted_average) {
      Eigen::Vector3d position = Eigen::Vector3d::Zero();
      std::vector<Eigen::Quaterniond> orientations;
      std::vector<double> weights;
      double weight_sum = 0.0;
      double squared_error = 0.0;
      for (std::size_t k = 0; k < solutions.size(); ++k) {
        const Pose pose = element_of(k);
        const double weight = 1.0 / (solutions[k].error_px * solutions[k].error_px + kErrorFloorPx * kErrorFloorPx);
        position += weight * pose.position;
        orientations.push_back(pose.orientation);
        weights.push_back(weight);
        weight_sum += weight;
        squared_error += solutions[k].error_px * solutions[k].error_px;
      }
      observation.camera_from_element.position = position / weight_sum;
      observation.camera_from_element.orientation = mean_orientation(orientations, weights);
      observation.reprojection_error_px = std::sqrt(squared_error / static_cast<double>(solutions.size()));
      return observation;
    }
    // Joint: every corner of every marker, in the element frame, refined together (Levenberg-
    // Marquardt) from the pose of the best-fitting marker.
    std::vector<cv::Point3d> object;
    std::vector<cv::Point2d> image;
    for (const std::size_t i : solved) {
      const auto corners = square_corners(seen[i].second->side);
      for (std::size_t c = 0; c < 4; ++c) {
        object.push_back(to_cv(seen[i].second->element_from_marker.to_isometry() * to_eigen(corners[c])));
        image.emplace_back(seen[i].first->corners[c]);
      }
    }
    cv::Vec3d rvec;
    cv::Vec3d tvec;
    detail::rvec_tvec_from_pose(element_of(best), rvec, tvec);
    try {
      cv::solvePnPRefineLM(object, image, camera_matrix, distortion, rvec, tvec);
    } catch (const cv::Exception&) {
      return std::nullopt;
    }
    std::vector<cv::Point2d> projected;
    cv::projectPoints(object, rvec, tvec, camera_matrix, distortion, projected);
    double squared_error = 0.0;
    for (std::size_t i = 0; i < image.size(); ++i) {
      const cv::Point2d e = projected[i] - image[i];
      squared_error += e.dot(e);
    }
    observation.camera_from_element = detail::pose_from_rvec_tvec(rvec, tvec);
    observation.reprojection_error_px = std::sqrt(squared_error / static_cast<double>(image.size()));
    if (!observation.camera_from_element.is_finite()) return std::nullopt;
    return observation;
  }
};

ElementPoseEstimator::ElementPoseEstimator(CameraCalibration calibration, MarkerMap map, EstimatorOptions options)
    : impl_(std::make_unique<Impl>()) {
  map.validate();
  if (options.table_window < 1) {
    throw InvalidInputError(fmt::format("pose estimator: table window of {} sightings", options.table_window));
  }
  if (!(options.ambiguity_ratio >= 1.0) || !(options.max_reprojection_error_px > 0.0)) {
    throw InvalidInputError(
        fmt::format("pose estimator: ambiguity ratio {} (at least 1) or reprojection limit {} px (positive)",
                    options.ambiguity_ratio, options.max_reprojection_error_px));
  }
  if (options.table_frame == TableFrameSource::calibration && !calibration.camera_in_table) {
    throw InvalidInputError(
        "pose estimator: the table frame is to come from the calibration, which has no camera_in_table");
  }
  if (options.table_frame == TableFrameSource::reference_marker && !map.table_reference) {
    throw InvalidInputError(
        "pose estimator: the table frame is to come from the reference marker, which the marker map has none of");
  }
  Impl& impl = *impl_;
  impl.camera_matrix = cv::Mat(calibration.camera_matrix, true);
  impl.distortion = cv::Mat(calibration.distortion, true);
  for (std::size_t i = 0; i < map.markers.size(); ++i) {
    const MarkerPlacement& placement = map.markers[i];
    impl.placement_of_id.emplace(placement.id, i);
    const auto known = std::find(impl.elements.begin(), impl.elements.end(), placement.element);
    if (known == impl.elements.end()) {
      impl.elements.push_back(placement.element);
      impl.placements_of_element.push_back({i});
    } else {
      impl.placements_of_element[static_cast<std::size_t>(known - impl.elements.begin())].push_back(i);
    }
  }
  impl.calibration = std::move(calibration);
  impl.map = std::move(map);
  impl.options = options;
}

ElementPoseEstimator::~ElementPoseEstimator() = default;
ElementPoseEstimator::ElementPoseEstimator(ElementPoseEstimator&&) noexcept = default;
ElementPoseEstimator& ElementPoseEstimator::operator=(ElementPoseEstimator&&) noexcept = default;

EstimatorResult ElementPoseEstimator::estimate(std::span<const MarkerDetection> detections) {
  Impl& impl = *impl_;
  EstimatorResult result;
  std::unordered_map<int, int> count_of_id;
  for (const MarkerDetection& detection : detections) ++count_of_id[detection.id];
  const std::optional<int> reference_id =
      impl.map.table_reference ? std::optional<int>(impl.map.table_reference->id) : std::nullopt;

  // Detections by element, each id at most once (a second copy of a marker in view makes both
  // untrustworthy); unknown ids collected.
  std::vector<std::vector<std::pair<const MarkerDetection*, const MarkerPlacement*>>> seen(impl.elements.size());
  const MarkerDetection* reference = nullptr;
  for (const MarkerDetection& detection : detections) {
    const int count = count_of_id[detection.id];
    if (count > 1) {
      if (std::find(result.duplicate_ids.begin(), result.duplicate_ids.end(), detection.id) ==
          result.duplicate_ids.end()) {
        result.duplicate_ids.push_back(detection.id);
      }
      continue;
    }
    if (reference_id && detection.id == *reference_id) {
      reference = &detection;
      continue;
    }
    const auto placement = impl.placement_of_id.find(detection.id);
    if (placement == impl.placement_of_id.end()) {
      result.unknown_ids.push_back(detection.id);
      continue;
    }
    const MarkerPlacement& marker = impl.map.markers[placement->second];
    const auto element = static_cast<std::size_t>(
        std::find(impl.elements.begin(), impl.elements.end(), marker.element) - impl.elements.begin());
    seen[element].emplace_back(&detection, &marker);
  }

  if (reference != nullptr) {
    const TableReference& table = *impl.map.table_reference;
    if (const auto solution = impl.solve_marker(*reference, table.side, impl.up_in_camera());
        solution && solution->error_px <= impl.options.max_reprojection_error_px) {
      impl.add_reference_sighting(table.table_from_marker * solution->camera_from_marker.inverse());
      result.reference_seen = true;
    }
  }

  const std::optional<Pose> table_from_camera = impl.table_from_camera();
  result.table_frame_known = table_from_camera.has_value();
  const Eigen::Vector3d up = impl.up_in_camera();
  for (std::size_t e = 0; e < impl.elements.size(); ++e) {
    if (seen[e].empty()) continue;
    auto observation = impl.observe(impl.elements[e], seen[e], up);
    if (!observation) continue;
    if (observation->reprojection_error_px > impl.options.max_reprojection_error_px) {
      ++result.rejected;
      continue;
    }
    if (table_from_camera)
      result.elements.push_back({observation->element, *table_from_camera * observation->camera_from_element});
    result.observations.push_back(std::move(*observation));
  }
  return result;
}

std::optional<Pose> ElementPoseEstimator::table_from_camera() const { return impl_->table_from_camera(); }

const char* ElementPoseEstimator::table_frame_description() const {
  const Impl& impl = *impl_;
  switch (impl.options.table_frame) {
    case TableFrameSource::camera:
      return "the camera frame";
    case TableFrameSource::calibration:
      return "the table frame of the calibration's camera_in_table";
    case TableFrameSource::reference_marker:
      return "the table frame of the reference marker";
    case TableFrameSource::automatic:
      if (impl.reference_estimate) return "the table frame of the reference marker";
      if (impl.calibration.camera_in_table) return "the table frame of the calibration's camera_in_table";
      if (impl.map.table_reference) return "the table frame of the reference marker (never seen)";
      return "the camera frame";
  }
  return "";
}

const CameraCalibration& ElementPoseEstimator::calibration() const { return impl_->calibration; }
const MarkerMap& ElementPoseEstimator::marker_map() const { return impl_->map; }

}  // namespace showme::perception
