// How one simulated subject moves, the same in every task and repetition: drawn once from the
// subject number, as a person's speed, handedness and manner stay theirs from trial to trial.
#pragma once

#include <Eigen/Core>

namespace showme::dataset {

struct SubjectHabits {
  bool left_handed{false};
  double peak_speed_mps{0.5};          // of a free reach, 0.3–0.8
  double carry_speed_factor{0.85};     // a held object is carried a little slower than a free reach
  double bow_fraction{0.06};           // signed lateral bow of a reach, as a fraction of its length
  double hesitation_probability{0.2};  // of a short stop in the middle of a reach
  double hesitation_s{0.3};
  Eigen::Vector2d grasp_offset_m{0.0, 0.0};  // hand marker from the object centre, in the object frame
  double grasp_height_m{0.07};               // hand marker above the object centre, 0.05–0.10
  double lift_height_m{0.05};                // extra height in the middle of a carry
  double pass_clearance_m{0.15};             // how close the subject likes to pass other objects
  double stroke_amplitude_fraction{0.8};
  double stroke_frequency_hz{1.0};   // back-and-forth cycles per second
  int stroke_cycles{5};              // 4–8
  double dwell_before_grasp_s{0.7};  // >= 0.5 s: grasp and carry stay distinguishable
  double dwell_after_release_s{0.4};
  double retreat_distance_m{0.3};     // how far the hand withdraws from a released object
  double tremor_amplitude_m{0.0004};  // sub-millimetre physiological tremor
  double tremor_frequency_hz{9.0};
};

// Subjects 4 and 9 (every subject number n with n % 5 == 4) are left-handed: 2 of the paper's 10.
[[nodiscard]] SubjectHabits habits_of_subject(int subject);

}  // namespace showme::dataset
