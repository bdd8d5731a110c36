#include "subject_habits.hpp"

#include <cmath>
#include <numbers>

#include "random_stream.hpp"

namespace showme::dataset {

SubjectHabits habits_of_subject(int subject) {
  // A stream of its own, independent of any demonstration seed: habits belong to the person.
  RandomStream random(mix_seed({0x5B1EC7ULL, static_cast<std::uint64_t>(subject)}));
  SubjectHabits habits;
  habits.left_handed = subject % 5 == 4;
  habits.peak_speed_mps = random.uniform(0.3, 0.8);
  habits.carry_speed_factor = random.uniform(0.75, 0.95);
  habits.bow_fraction = random.sign() * random.uniform(0.03, 0.12);
  habits.hesitation_probability = random.uniform(0.05, 0.5);
  habits.hesitation_s = random.uniform(0.2, 0.5);
  const double offset = random.uniform(0.0, 0.04);
  const double direction = random.uniform(0.0, 2.0 * std::numbers::pi);
  habits.grasp_offset_m = Eigen::Vector2d(offset * std::cos(direction), offset * std::sin(direction));
  habits.grasp_height_m = random.uniform(0.05, 0.10);
  habits.lift_height_m = random.uniform(0.03, 0.08);
  habits.pass_clearance_m = random.uniform(0.13, 0.18);
  habits.stroke_amplitude_fraction = random.uniform(0.6, 1.0);
  habits.stroke_frequency_hz = random.uniform(0.8, 1.5);
  habits.stroke_cycles = random.integer(4, 8);
  habits.dwell_before_grasp_s = random.uniform(0.5, 1.1);
  habits.dwell_after_release_s = random.uniform(0.2, 0.6);
  habits.retreat_distance_m = random.uniform(0.25, 0.4);
  habits.tremor_amplitude_m = random.uniform(0.0002, 0.0008);
  habits.tremor_frequency_hz = random.uniform(8.0, 11.0);
  return habits;
}

}  // namespace showme::dataset
