// The thresholds of the scene graph's interaction decisions, with their defaults
// (docs/algorithm.md, "Parameters").
#pragma once

namespace showme::scene {

struct SceneGraphParameters {
  double epsilon_mi_bits{0.05};         // MI above this: the two elements share information
  double hand_object_distance{0.15};    // d_ho, metres
  double object_object_distance{0.20};  // d_oo, metres
  double same_direction_degrees{30.0};  // dynamic OO: displacements within this angle
  double minimum_displacement{0.01};    // "moving": displacement longer than this (= q)
  double frame_rate_hz{30.0};           // sample rate of the pose stream
  // Robust mode: of the objects the hand manipulates and is over (box footprint grown by
  // footprint_margin), the largest is the one it holds — a tray rather than the cup on it that
  // happens to be nearer. Needs object sizes; off in the paper's mode.
  bool prefer_object_under_hand{false};
  double footprint_margin{0.02};
  // Robust mode: an object is manipulated only if it moves, i.e. its positions over the window
  // span more than this (metres); under jitter a still object's entropy is no longer 0. 0: off.
  double minimum_motion_m{0.0};

  // Throws showme::InvalidInputError naming the first unusable parameter.
  void validate() const;
};

}  // namespace showme::scene
