// Synthetic demonstrations of the paper's tasks: a simulated subject performs a task script, the
// camera's pose stream is sampled at 30 Hz, and the ground truth is written from what the script did.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/core/segmentation.hpp"
#include "showme/dataset/task_catalog.hpp"

namespace showme::dataset {

struct DemonstrationSpec {
  Task task{Task::kMoveCup};
  int subject{1};     // 1..10 in the paper; the subject's habits follow from this number alone
  int repetition{1};  // with `seed`, varies the layout and the timing of one subject's performances
  std::uint64_t seed{0};
  double noise_sigma_m = 0;  // Gaussian position noise on every coordinate of every row
  double dropout_rate = 0;   // fraction of rows removed, singly and in short bursts
  friend bool operator==(const DemonstrationSpec&, const DemonstrationSpec&) = default;
};

// A background object the carried object passed within d_oo of without interacting with it.
struct PassBy {
  std::string carried;
  std::string passed;
  std::uint64_t frame{0};        // the frame of closest approach
  double closest_distance_m{0};  // in the table plane, object centre to object centre
  double speed_mps{0};           // of the carried object at that frame
};

struct Demonstration {
  DemonstrationSpec spec;
  std::string id;  // e.g. "kitchen_toast_s03_r2"; the same for every noise level
  PoseStream poses;
  SceneDescription scene;
  Segmentation ground_truth;             // activities with their primitives; units are left empty
  std::vector<std::string> distractors;  // objects never touched (some of them passed by)
  std::vector<PassBy> pass_bys;          // from the noise-free trajectories
};

// Deterministic: the same spec gives the same demonstration, sample for sample. The noise-free
// base depends on (task, subject, repetition, seed) only; noise and dropouts come from their own
// random stream seeded by (seed, noise_sigma_m, dropout_rate). Throws InvalidInputError for a
// subject or repetition below 1, a negative or non-finite sigma, or a dropout rate outside [0, 1).
[[nodiscard]] Demonstration generate_demonstration(const DemonstrationSpec& spec);

// "<context>_<task name>_s<subject, 2 digits>_r<repetition>".
[[nodiscard]] std::string demonstration_id(const DemonstrationSpec& spec);

}  // namespace showme::dataset
