// From one image's marker detections to the 6D pose of every element in the table frame:
// solvePnP (IPPE_SQUARE) per marker with the tabletop's choice between its two solutions, one
// joint pose per element over all its markers, and a running estimate of where the camera hangs.
// An element's pose is T_camera_marker * T_element_marker^-1: the element's own frame (an
// object's box centre, docs/formats.md), whatever face its markers are on.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "showme/core/element_poses.hpp"
#include "showme/core/pose.hpp"
#include "showme/perception/camera_calibration.hpp"
#include "showme/perception/marker_detector.hpp"
#include "showme/perception/marker_map.hpp"

namespace showme::perception {

// Which frame the poses are given in.
enum class TableFrameSource {
  // The reference marker when the map has one (the calibration's camera_in_table until it is
  // first seen), else the calibration's camera_in_table, else the camera frame.
  automatic,
  reference_marker,  // only the reference marker: frames before it is first seen get no poses
  calibration,       // only camera_in_table (InvalidInputError at construction when absent)
  camera,            // the camera frame itself (OpenCV's: x right, y down, z forward)
};

// How the markers of an element that carries several become one pose.
enum class MarkerFusion {
  joint_pnp,         // one solvePnP over all their corners, through each element_from_marker
  weighted_average,  // each marker's own pose carried to the element, averaged by 1/error²
};

struct EstimatorOptions {
  TableFrameSource table_frame{TableFrameSource::automatic};
  // T_table_camera is the robust mean of the last this-many per-frame sightings of the reference
  // marker (the camera is static; one sighting jitters by millimetres).
  int table_window{300};
  // IPPE_SQUARE returns two poses of a square. The one whose normal is nearer the table's up
  // axis (the camera's -z before the table is known) wins, unless its reprojection error is more
  // than this many times the other's and half a pixel more: markers of a tabletop scene lie on
  // top faces and the back of a hand, facing the camera, and for a small marker the two poses
  // reproject within the noise of each other.
  double ambiguity_ratio{4.0};
  MarkerFusion fusion{MarkerFusion::joint_pnp};
  // An element pose whose RMS reprojection error over its corners exceeds this is dropped.
  double max_reprojection_error_px{3.0};
};

// The pose of one element in one image, before the table frame is applied.
struct ElementObservation {
  std::string element;
  Pose camera_from_element;  // T_camera_element
  int markers{0};            // markers of the element that went into it
  double reprojection_error_px{0.0};
};

struct EstimatorResult {
  std::vector<ElementPose> elements;  // in the table frame; absent when not seen
  std::vector<ElementObservation> observations;
  std::vector<int> unknown_ids;    // detected ids the map does not list, this image
  std::vector<int> duplicate_ids;  // ids detected more than once in this image (dropped)
  bool reference_seen{false};      // the table reference marker was measured here
  bool table_frame_known{false};   // false: no poses could be given this frame
  int rejected{0};                 // element poses dropped for their reprojection error
};

class ElementPoseEstimator {
 public:
  // Throws InvalidInputError for a map that does not validate, or TableFrameSource::calibration
  // without camera_in_table, or TableFrameSource::reference_marker without a reference in the map.
  ElementPoseEstimator(CameraCalibration calibration, MarkerMap map, EstimatorOptions options = {});
  ~ElementPoseEstimator();
  ElementPoseEstimator(ElementPoseEstimator&&) noexcept;
  ElementPoseEstimator& operator=(ElementPoseEstimator&&) noexcept;
  ElementPoseEstimator(const ElementPoseEstimator&) = delete;
  ElementPoseEstimator& operator=(const ElementPoseEstimator&) = delete;

  // Updates the table frame estimate with this image's reference sighting, then gives the poses.
  [[nodiscard]] EstimatorResult estimate(std::span<const MarkerDetection> detections);

  // T_table_camera in force now (identity for TableFrameSource::camera); nullopt until known.
  [[nodiscard]] std::optional<Pose> table_from_camera() const;
  [[nodiscard]] const char* table_frame_description() const;  // for reports: "reference marker", ...
  [[nodiscard]] const CameraCalibration& calibration() const;
  [[nodiscard]] const MarkerMap& marker_map() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace showme::perception
