// The paper's point of comparison (§V.A): interactions from velocities instead of information, as
// scene graphs (docs/algorithm.md, "Scene graphs") with velocity tests in place of MI and h_d,
// segmented by the same code so that its primitives compare one to one with showme's.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/core/segmentation.hpp"
#include "showme/segmentation/task_segmenter.hpp"

namespace showme::evaluation {

// Every threshold of the baseline. Speeds are planar (x, y: the table plane, as showme's default
// axes). The defaults of the four tuned ones (n, v_move = v_still, v_rel, complexity) were chosen
// once, on the tuning benchmark only, never on the evaluation set, by the grid search
//   showme eval --tune-velocity --benchmark examples/benchmark/tuning.yaml --noise 0,0.01,0.03,0.05
// (most successes over the four noise levels: 66.3% mean there; docs/evaluation.md). d_ho, d_oo
// are showme's defaults.
struct VelocityParameters {
  // Positions are box-averaged over frames k-n ... k+n, and the velocity at k is the central
  // difference of the averages at k+n and k-n over 2n frames: the noise of a raw difference over
  // a few frames would swamp a hand's speed at a few centimetres of detector noise.
  int smoothing_half_window{12};
  double moving_speed{0.18};            // v_move, m/s: an element faster than this moves
  double still_speed{0.18};             // an element slower than this is nearly still (contact-only)
  double relative_speed{0.15};          // v_rel, m/s: two elements slower than this w.r.t. each other move together
  double hand_object_distance{0.15};    // d_ho, m, between the averaged positions
  double object_object_distance{0.20};  // d_oo, m
  // The held object slows near the background object: its speed decreasing over the last
  // trend_length values (the trend rule of docs/algorithm.md, "Trends", applied to speed).
  int trend_length{20};
  // Interaction complexity (move_pattern): the held object's speed rises more than this above
  // its lowest value so far in an HOO unit (m/s). Passed to the segmentation as its tolerance.
  double complexity_tolerance{0.02};
  int max_gap{10};  // gap filling as showme's, so both methods see the same detections
  double frame_rate_hz{30.0};

  // Throws showme::InvalidInputError naming the first unusable parameter.
  void validate() const;
};

struct VelocityAnalysis {
  // Per hand, one entry per frame; the HO edge's `mi` carries the held object's speed (m/s),
  // which the segmentation uses for the representative graph and the interaction complexity.
  std::vector<segmentation::HandGraphs> hands;
  Segmentation segmentation;
};

// Elements of the pose stream not in the scene are ignored. A demonstration in which nothing is
// manipulated gives an empty segmentation (no error: the comparison reports it).
[[nodiscard]] VelocityAnalysis analyze_by_velocity(const PoseStream& poses, const SceneDescription& scene,
                                                   const VelocityParameters& parameters = {});

}  // namespace showme::evaluation
