// The robust mode's interaction decision under synthetic jitter: two still, independent elements
// must not look like a manipulation, and a hand carrying an object must, at every noise level.
// Counted over the frames whose window is complete (acceptance: at least 99% right).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "showme/analysis/demonstration_analysis.hpp"

namespace showme::analysis {
namespace {

constexpr int kFrames = 900;
constexpr int kWindowedFrames = kFrames - 39;

PoseSample sample_at(int frame, const std::string& element, const Eigen::Vector3d& position) {
  PoseSample sample;
  sample.frame = frame;
  sample.time_s = frame / 30.0;
  sample.element = element;
  sample.pose.position = position;
  return sample;
}

SceneDescription hand_and_cup() {
  SceneDescription scene;
  scene.hands = {"hand"};
  scene.objects = {{"cup", std::array<double, 3>{0.08, 0.08, 0.1}}};
  return scene;
}

// `path(frame)` is the cup's true position; the hand rides 2 cm beside it when carrying, or
// rests 5 cm away from a still cup. Both get their own independent jitter.
template <class Path>
PoseStream jittered(double sigma, unsigned seed, Path path) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  const auto jitter = [&] { return Eigen::Vector3d(noise(random), noise(random), 0.0); };
  PoseStream stream;
  for (int frame = 0; frame < kFrames; ++frame) {
    const Eigen::Vector3d cup = path(frame);
    stream.samples.push_back(sample_at(frame, "hand", cup + Eigen::Vector3d(0.02, 0.0, 0.08) + jitter()));
    stream.samples.push_back(sample_at(frame, "cup", cup + jitter()));
  }
  return stream;
}

double manipulation_fraction(const PoseStream& poses, DetectionMode mode = DetectionMode::kRobust) {
  AnalysisParameters parameters;
  parameters.mode = mode;
  const auto result = detect_interactions(poses, "synthetic", hand_and_cup(), parameters);
  int manipulating = 0;
  for (const auto& graph : result.scene_graphs) {
    if (graph.ho.type == HoType::kManipulation) ++manipulating;
  }
  return static_cast<double>(manipulating) / kWindowedFrames;
}

class RobustDetection : public ::testing::TestWithParam<double> {};

TEST_P(RobustDetection, IndependentStillElementsDoNotShareInformation) {
  const auto still = [](int) { return Eigen::Vector3d(0.3, 0.2, 0.05); };
  EXPECT_LE(manipulation_fraction(jittered(GetParam(), 11, still)), 0.01) << "sigma " << GetParam();
}

TEST_P(RobustDetection, AHandCarryingAnObjectManipulatesIt) {
  // A smooth wander at about 0.2 m/s, as a person carries a cup around the table.
  const auto carried = [](int frame) {
    const double t = frame / 30.0;
    return Eigen::Vector3d(0.3 + 0.25 * std::sin(0.8 * t), 0.2 + 0.15 * std::sin(1.3 * t + 0.5), 0.05);
  };
  EXPECT_GE(manipulation_fraction(jittered(GetParam(), 12, carried)), 0.99) << "sigma " << GetParam();
}

// The control: the same still scene under the paper's plug-in rule is "manipulated" much of the
// time, which is why the robust mode exists (docs/analysis.md).
TEST(PaperModeUnderJitter, MistakesJitterForSharedInformation) {
  const auto still = [](int) { return Eigen::Vector3d(0.3, 0.2, 0.05); };
  EXPECT_GE(manipulation_fraction(jittered(0.003, 11, still), DetectionMode::kPaper), 0.2);
}

INSTANTIATE_TEST_SUITE_P(NoiseLevels, RobustDetection, ::testing::Values(0.0, 0.001, 0.003, 0.005, 0.01, 0.03));

}  // namespace
}  // namespace showme::analysis
