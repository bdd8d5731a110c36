// The robust mode's jitter estimate and the choices it makes from it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "showme/analysis/noise_adaptation.hpp"

namespace showme::analysis {
namespace {

infotheory::Track noisy_walk(double sigma, unsigned seed) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  infotheory::Track track;
  for (int frame = 0; frame < 900; ++frame) {
    // A smooth carry back and forth: its second differences are far below any jitter tested.
    const double x = 0.3 * std::sin(frame / 60.0);
    track.push_back(Pose{Eigen::Vector3d(x + noise(random), 0.1 + noise(random), 0.0), Eigen::Quaterniond::Identity()});
  }
  return track;
}

TEST(NoiseAdaptation, JitterEstimateFindsTheNoiseUnderSmoothMotion) {
  for (const double sigma : {0.001, 0.003, 0.01, 0.03}) {
    EXPECT_NEAR(estimate_jitter(noisy_walk(sigma, 7)), sigma, 0.1 * sigma) << "sigma " << sigma;
  }
  EXPECT_LT(estimate_jitter(noisy_walk(0.0, 7)), 1e-4);
}

TEST(NoiseAdaptation, NoJitterMeansNoSmoothingAndTheSpecQuantum) {
  const auto adaptation = adapt_to_noise({0.0, 0.0}, 0.01, RobustParameters{});
  EXPECT_EQ(adaptation.smoothing_half_width, 0);
  EXPECT_DOUBLE_EQ(adaptation.quantum_m, 0.01);
}

TEST(NoiseAdaptation, MoreJitterMeansMoreSmoothingAndWiderBins) {
  const RobustParameters parameters;
  const auto small = adapt_to_noise({0.003}, 0.01, parameters);
  const auto large = adapt_to_noise({0.03}, 0.01, parameters);
  EXPECT_GT(small.smoothing_half_width, 0);
  EXPECT_EQ(large.smoothing_half_width, parameters.max_smoothing_half_width);
  EXPECT_GT(large.quantum_m, 0.01);
  EXPECT_LT(large.residual_jitter_m, 0.03 / 5.0);
}

TEST(NoiseAdaptation, SmoothingAveragesPresentNeighboursAndKeepsGapsMissing) {
  infotheory::Track track(5);
  track[0] = Pose{Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Quaterniond::Identity()};
  track[1] = Pose{Eigen::Vector3d(0.3, 0.0, 0.0), Eigen::Quaterniond::Identity()};
  track[3] = Pose{Eigen::Vector3d(0.6, 0.0, 0.0), Eigen::Quaterniond::Identity()};
  const auto smoothed = smooth_track(track, 1);
  ASSERT_TRUE(smoothed[1].has_value());
  EXPECT_DOUBLE_EQ(smoothed[1]->position.x(), 0.15);  // frames 0 and 1; frame 2 is missing
  EXPECT_FALSE(smoothed[2].has_value());
  EXPECT_DOUBLE_EQ(smoothed[3]->position.x(), 0.6);
}

}  // namespace
}  // namespace showme::analysis
