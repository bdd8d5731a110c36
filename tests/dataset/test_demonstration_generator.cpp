// The generator judged by its own motion, never by the analysis: the ground truth of every task
// written out by hand, and checks that the script does what it claims (the held object moves with
// the hand, distractors stay still and apart, the hand leaves after a release), determinism and
// the noise that leaves the base demonstration untouched.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "showme/core/error.hpp"
#include "showme/core/segmentation_json.hpp"
#include "showme/dataset/demonstration_generator.hpp"
#include "showme/dataset/demonstration_writer.hpp"

namespace showme::dataset {
namespace {

using Tracks = std::map<std::string, std::vector<Eigen::Vector3d>>;

std::vector<std::vector<std::string>> primitives_of(const Demonstration& demonstration) {
  std::vector<std::vector<std::string>> activities;
  for (const auto& activity : demonstration.ground_truth.activities) {
    std::vector<std::string> primitives;
    for (const auto& primitive : activity.primitives) primitives.push_back(primitive_notation(primitive));
    activities.push_back(primitives);
  }
  return activities;
}

// Positions per element per frame; the noise-free stream has every element in every frame.
Tracks tracks_of(const PoseStream& stream) {
  Tracks tracks;
  for (const auto& sample : stream.samples) tracks[sample.element].push_back(sample.pose.position);
  return tracks;
}

double planar(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).head<2>().norm(); }

using Expected = std::vector<std::vector<std::string>>;

void expect_truth(Task task, const Expected& expected) {
  const auto demonstration = generate_demonstration({task, 1, 1, 11});
  EXPECT_EQ(primitives_of(demonstration), expected) << task_info(task).name;
  for (const auto& activity : demonstration.ground_truth.activities) {
    EXPECT_EQ(activity.hand, "right_hand");
    EXPECT_TRUE(activity.units.empty());
    EXPECT_LT(activity.start_frame, activity.end_frame);
  }
}

TEST(DemonstrationGenerator, GroundTruthOfEveryKitchenTask) {
  expect_truth(Task::kMoveCup, {{"move_to(cup)", "grasp(cup)", "move_away(cup)", "release(cup)"}});
  expect_truth(Task::kMoveTrayWithCups, {{"move_to(tray)", "grasp(tray)", "move_away(tray)", "release(tray)"}});
  expect_truth(Task::kToast, {{"move_to(glass_1)", "grasp(glass_1)", "move_to(glass_1, glass_2)",
                               "move_pattern(glass_1, glass_2)", "move_away(glass_1)", "release(glass_1)"}});
  expect_truth(Task::kCupsOnTray, {{"move_to(cup_1)", "grasp(cup_1)", "move_to(cup_1, tray)", "release(cup_1)"},
                                   {"move_to(cup_2)", "grasp(cup_2)", "move_to(cup_2, tray)", "release(cup_2)"}});
  expect_truth(Task::kCleanCooker, {{"move_to(sponge)", "grasp(sponge)", "move_to(sponge, cooker)",
                                     "move_pattern(sponge, cooker)", "move_away(sponge)", "release(sponge)"}});
}

TEST(DemonstrationGenerator, GroundTruthOfEveryWorkshopTask) {
  expect_truth(Task::kMoveProfile, {{"move_to(profile)", "grasp(profile)", "move_away(profile)", "release(profile)"}});
  expect_truth(Task::kMoveAssembly, {{"move_to(profile)", "grasp(profile)", "move_away(profile)", "release(profile)"}});
  expect_truth(Task::kMarkProfile, {{"move_to(profile)", "grasp(profile)", "move_to(profile, ink_pad)",
                                     "move_pattern(profile, ink_pad)", "move_away(profile)", "release(profile)"}});
  expect_truth(Task::kWeighAndBox,
               {{"move_to(profile_c)", "grasp(profile_c)", "move_to(profile_c, scale)", "release(profile_c)"},
                {"move_to(profile_c)", "grasp(profile_c)", "move_to(profile_c, box)", "release(profile_c)"}});
  expect_truth(Task::kPolishStone, {{"move_to(cloth)", "grasp(cloth)", "move_to(cloth, stone)",
                                     "move_pattern(cloth, stone)", "move_away(cloth)", "release(cloth)"}});
}

// Every frame in which an object moves lies in an activity, during which it keeps its distance
// to the hand (it is held, or rides on what is held).
void expect_objects_move_only_with_the_hand(const Demonstration& demonstration, const Tracks& tracks) {
  const auto& hand = tracks.at(demonstration.scene.hands.at(0));
  for (const auto& object : demonstration.scene.object_names()) {
    const auto& track = tracks.at(object);
    for (std::size_t frame = 1; frame < track.size(); ++frame) {
      if ((track[frame] - track[frame - 1]).norm() == 0.0) continue;
      const auto activity =
          std::find_if(demonstration.ground_truth.activities.begin(), demonstration.ground_truth.activities.end(),
                       [&](const Activity& a) { return a.start_frame < frame && frame <= a.end_frame; });
      ASSERT_NE(activity, demonstration.ground_truth.activities.end())
          << demonstration.id << ": " << object << " moves at frame " << frame << " outside every activity";
      const double held_at_start = (track[activity->start_frame] - hand[activity->start_frame]).norm();
      EXPECT_NEAR((track[frame] - hand[frame]).norm(), held_at_start, 1e-9)
          << demonstration.id << ": " << object << " frame " << frame;
    }
  }
}

void expect_sane_script(const Demonstration& demonstration) {
  const auto tracks = tracks_of(demonstration.poses);
  const auto frames = demonstration.ground_truth.frames;
  const auto& hand = tracks.at(demonstration.scene.hands.at(0));
  ASSERT_EQ(hand.size(), frames);
  EXPECT_GE(frames, 7U * 30U) << demonstration.id;
  EXPECT_LE(frames, 35U * 30U) << demonstration.id;  // typically 8–25 s; a slow subject crossing the table takes longer
  for (const auto& sample : demonstration.poses.samples) {
    ASSERT_NEAR(sample.pose.orientation.norm(), 1.0, 1e-12);
    ASSERT_GE(sample.pose.position.z(), 0.0) << sample.element;
  }
  expect_objects_move_only_with_the_hand(demonstration, tracks);
  for (const auto& distractor : demonstration.distractors) {
    const auto& still = tracks.at(distractor);
    EXPECT_EQ(still.front(), still.back()) << distractor;
    for (const auto& activity : demonstration.ground_truth.activities) {
      const auto& held = tracks.at(activity.object);
      for (std::size_t frame = 0; frame < frames; ++frame) {
        ASSERT_GE(planar(held[frame], still.front()), 0.12)
            << demonstration.id << ": " << activity.object << " over " << distractor;
      }
    }
  }
  for (const auto& pass : demonstration.pass_bys) {
    EXPECT_GE(pass.closest_distance_m, 0.12) << demonstration.id;
    EXPECT_LT(pass.closest_distance_m, 0.2) << demonstration.id;
    EXPECT_GT(pass.speed_mps, 0.0) << demonstration.id;
  }
  for (const auto& activity : demonstration.ground_truth.activities) {
    const auto& held = tracks.at(activity.object);
    // A still hand for at least half a second before the grasp: reach and carry stay apart.
    for (std::size_t frame = activity.start_frame - 15; frame < activity.start_frame; ++frame) {
      EXPECT_LT((hand[frame] - hand[activity.start_frame]).norm(), 0.003) << demonstration.id;
    }
    // The object comes to rest (but for the hand's sub-millimetre tremor) before the release, and
    // the hand leaves it by more than d_ho within 2 s of the release.
    for (std::size_t frame = activity.end_frame - 5; frame <= activity.end_frame; ++frame) {
      EXPECT_LT((held[frame] - held[activity.end_frame]).norm(), 0.002) << demonstration.id;
    }
    bool left = false;
    for (std::size_t frame = activity.end_frame; frame < std::min<std::size_t>(frames, activity.end_frame + 60);
         ++frame) {
      left = left || planar(hand[frame], held[activity.end_frame]) > 0.2;
    }
    EXPECT_TRUE(left) << demonstration.id << ": the hand stays at " << activity.object;
    // The carried object really travels.
    double farthest = 0.0;
    for (std::size_t frame = activity.start_frame; frame <= activity.end_frame; ++frame) {
      farthest = std::max(farthest, planar(held[frame], held[activity.start_frame]));
    }
    EXPECT_GT(farthest, 0.15) << demonstration.id;
  }
}

std::vector<Demonstration> sample_demonstrations() {
  std::vector<Demonstration> demonstrations;
  for (const auto& info : all_tasks()) {
    for (int subject = 1; subject <= 10; subject += 3) {
      for (int repetition = 1; repetition <= 2; ++repetition) {
        demonstrations.push_back(
            generate_demonstration({info.task, subject, repetition,
                                    static_cast<std::uint64_t>(1000 * subject + 10 * info.number + repetition)}));
      }
    }
  }
  return demonstrations;
}

TEST(DemonstrationGenerator, ScriptsDoWhatTheGroundTruthSays) {
  int pass_bys = 0;
  for (const auto& demonstration : sample_demonstrations()) {
    SCOPED_TRACE(demonstration.id);
    expect_sane_script(demonstration);
    pass_bys += static_cast<int>(demonstration.pass_bys.size());
  }
  EXPECT_GT(pass_bys, 10);  // some repetitions pass objects by, as they should
}

TEST(DemonstrationGenerator, WipingStaysOnTheSurface) {
  for (const auto task : {Task::kCleanCooker, Task::kPolishStone}) {
    for (int subject = 1; subject <= 10; ++subject) {
      const auto demonstration = generate_demonstration({task, subject, 1, 42});
      const auto tracks = tracks_of(demonstration.poses);
      const auto& activity = demonstration.ground_truth.activities.at(0);
      const auto& surface = tracks.at(activity.primitives.at(2).target).front();
      const auto& tool = tracks.at(activity.object);
      // Within d_oo of the surface centre in one run: the strokes never leave it.
      int entries = 0;
      bool inside = false;
      for (std::size_t frame = 0; frame < tool.size(); ++frame) {
        const bool now = planar(tool[frame], surface) < 0.2;
        if (now && !inside) ++entries;
        inside = now;
      }
      EXPECT_EQ(entries, 1) << demonstration.id;
    }
  }
}

TEST(DemonstrationGenerator, HandednessFollowsTheSubject) {
  for (int subject = 1; subject <= 10; ++subject) {
    const auto demonstration = generate_demonstration({Task::kMoveCup, subject, 1, 3});
    EXPECT_EQ(demonstration.scene.hands,
              std::vector<std::string>{subject == 4 || subject == 9 ? "left_hand" : "right_hand"});
  }
}

TEST(DemonstrationGenerator, IdNamesContextTaskSubjectAndRepetition) {
  EXPECT_EQ(demonstration_id({Task::kToast, 3, 2, 0}), "kitchen_toast_s03_r2");
  EXPECT_EQ(demonstration_id({Task::kWeighAndBox, 10, 5, 0}), "workshop_weigh_and_box_s10_r5");
}

std::string file_text(const std::filesystem::path& path) {
  std::ifstream input(path, std::ios::binary);
  std::stringstream text;
  text << input.rdbuf();
  return text.str();
}

TEST(DemonstrationGenerator, SameSpecGivesTheSameFiles) {
  const DemonstrationSpec spec{Task::kCupsOnTray, 4, 3, 4043, 0.01, 0.05};
  const auto base = std::filesystem::temp_directory_path() / fmt::format("showme_test_generator_{}", ::getpid());
  std::filesystem::remove_all(base);
  write_demonstration(generate_demonstration(spec), base / "a");
  write_demonstration(generate_demonstration(spec), base / "b");
  for (const char* name : {"poses.csv", "scene.yaml", "ground_truth.json"}) {
    const auto a = file_text(base / "a" / name);
    EXPECT_FALSE(a.empty()) << name;
    EXPECT_EQ(a, file_text(base / "b" / name)) << name;
  }
  std::filesystem::remove_all(base);
}

TEST(DemonstrationGenerator, RepetitionsDiffer) {
  const auto first = generate_demonstration({Task::kToast, 2, 1, 2031});
  const auto second = generate_demonstration({Task::kToast, 2, 2, 2032});
  EXPECT_NE(first.poses, second.poses);
  EXPECT_NE(first.ground_truth.frames, second.ground_truth.frames);
}

TEST(DemonstrationGenerator, NoiseLeavesTheBaseDemonstrationUntouched) {
  const DemonstrationSpec clean{Task::kCleanCooker, 5, 2, 5052};
  const auto base = generate_demonstration(clean);
  for (const double sigma : {0.01, 0.03, 0.05}) {
    auto spec = clean;
    spec.noise_sigma_m = sigma;
    const auto noisy = generate_demonstration(spec);
    EXPECT_EQ(noisy.ground_truth, base.ground_truth);
    EXPECT_EQ(noisy.scene, base.scene);
    ASSERT_EQ(noisy.poses.samples.size(), base.poses.samples.size());
    double sum = 0.0;
    double squares = 0.0;
    for (std::size_t i = 0; i < base.poses.samples.size(); ++i) {
      const auto& a = base.poses.samples[i];
      const auto& b = noisy.poses.samples[i];
      ASSERT_EQ(a.frame, b.frame);
      ASSERT_EQ(a.element, b.element);
      ASSERT_EQ(a.pose.orientation.coeffs(), b.pose.orientation.coeffs());
      const Eigen::Vector3d delta = b.pose.position - a.pose.position;
      sum += delta.sum();
      squares += delta.squaredNorm();
    }
    const double n = 3.0 * static_cast<double>(base.poses.samples.size());
    EXPECT_NEAR(sum / n, 0.0, 4.0 * sigma / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(squares / n), sigma, 0.03 * sigma);
  }
}

TEST(DemonstrationGenerator, DropoutsRemoveRowsAtTheRateAlsoInBursts) {
  auto spec = DemonstrationSpec{Task::kWeighAndBox, 7, 1, 7041};
  const auto base = generate_demonstration(spec);
  spec.dropout_rate = 0.1;
  const auto lossy = generate_demonstration(spec);
  const double kept = static_cast<double>(lossy.poses.samples.size()) / static_cast<double>(base.poses.samples.size());
  EXPECT_NEAR(kept, 0.9, 0.025);
  // Kept rows are the base rows, and some losses span several frames of one element.
  std::map<std::string, std::vector<std::int64_t>> frames;
  std::size_t j = 0;
  for (const auto& sample : lossy.poses.samples) {
    while (!(base.poses.samples[j].frame == sample.frame && base.poses.samples[j].element == sample.element)) ++j;
    ASSERT_EQ(base.poses.samples[j], sample);
    frames[sample.element].push_back(sample.frame);
  }
  int bursts = 0;
  for (const auto& [element, list] : frames) {
    for (std::size_t i = 1; i < list.size(); ++i) bursts += list[i] - list[i - 1] > 2 ? 1 : 0;
  }
  EXPECT_GT(bursts, 5);
}

TEST(DemonstrationGenerator, RejectsBadSpecs) {
  EXPECT_THROW((void)generate_demonstration({Task::kToast, 0, 1, 1}), InvalidInputError);
  EXPECT_THROW((void)generate_demonstration({Task::kToast, 1, 0, 1}), InvalidInputError);
  EXPECT_THROW((void)generate_demonstration({Task::kToast, 1, 1, 1, -0.01}), InvalidInputError);
  EXPECT_THROW((void)generate_demonstration({Task::kToast, 1, 1, 1, 0.0, 1.0}), InvalidInputError);
}

}  // namespace
}  // namespace showme::dataset
