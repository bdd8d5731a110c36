// Hand-worked entropies (docs/algorithm.md, "Entropy"), from scratch and sliding; the mutual
// informations built on them are in test_mutual_information.cpp.
#include <cmath>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "showme/core/error.hpp"
#include "showme/infotheory/element_measures.hpp"
#include "showme/infotheory/entropy.hpp"
#include "showme/infotheory/information_parameters.hpp"
#include "showme/infotheory/sliding_entropy.hpp"

namespace showme::infotheory {
namespace {

constexpr double kTolerance = 1e-12;

SlidingEntropy sliding_of(const std::vector<Bin>& bins) {
  SlidingEntropy entropy;
  for (const Bin bin : bins) {
    entropy.add(bin);
  }
  return entropy;
}

TEST(Entropy, ConstantWindowHasZeroBits) {
  const std::vector<Bin> constant(40, -7);
  EXPECT_EQ(entropy_bits(constant), 0.0);
  EXPECT_EQ(sliding_of(constant).entropy_bits(), 0.0);
}

TEST(Entropy, EmptyWindowHasZeroBits) {
  EXPECT_EQ(entropy_bits(std::vector<Bin>{}), 0.0);
  EXPECT_EQ(SlidingEntropy{}.entropy_bits(), 0.0);
}

TEST(Entropy, FortyDistinctBinsHaveLog2FortyBits) {
  std::vector<Bin> distinct(40);
  std::iota(distinct.begin(), distinct.end(), -20);
  EXPECT_NEAR(entropy_bits(distinct), std::log2(40.0), kTolerance);
  EXPECT_NEAR(sliding_of(distinct).entropy_bits(), std::log2(40.0), kTolerance);
}

TEST(Entropy, UnevenCounts) {
  // Counts 2, 1, 1 of 4: H = 1/2 * 1 + 1/4 * 2 + 1/4 * 2 = 1.5 bits.
  const std::vector<Bin> bins{5, 5, 6, 7};
  EXPECT_NEAR(entropy_bits(bins), 1.5, kTolerance);
  EXPECT_NEAR(sliding_of(bins).entropy_bits(), 1.5, kTolerance);
}

TEST(Entropy, SlidingRemovalRestoresEarlierValue) {
  SlidingEntropy entropy = sliding_of({1, 1, 2, 3});
  entropy.add(9);
  entropy.remove(9);
  EXPECT_NEAR(entropy.entropy_bits(), 1.5, kTolerance);
  entropy.remove(1);
  entropy.remove(2);
  // {1, 3}: one bit.
  EXPECT_NEAR(entropy.entropy_bits(), 1.0, kTolerance);
  EXPECT_THROW(entropy.remove(2), InvalidInputError);
}

TEST(AverageDistance, UsesOnlyTheConfiguredAxes) {
  const std::vector<Eigen::Vector3d> a{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  const std::vector<Eigen::Vector3d> b{{0.3, 0.4, 1.0}, {0.6, 0.8, 1.0}};
  InformationParameters parameters;
  // Plane distances 0.5 and 1.0.
  EXPECT_NEAR(average_distance(a, b, parameters), 0.75, kTolerance);
  parameters.axes = {Axis::kX, Axis::kY, Axis::kZ};
  EXPECT_NEAR(average_distance(a, b, parameters), (std::sqrt(1.25) + std::sqrt(2.0)) / 2.0, kTolerance);
}

TEST(InformationParameters, DefaultsAreTheSpecs) {
  const InformationParameters parameters;
  EXPECT_EQ(parameters.quantum, 0.01);
  EXPECT_EQ(parameters.window_size, 40);
  EXPECT_EQ(parameters.window_before, 20);
  EXPECT_EQ(parameters.window_after(), 19);
  EXPECT_EQ(parameters.max_gap, 10);
  EXPECT_EQ(parameters.axes, (std::vector<Axis>{Axis::kX, Axis::kY}));
  EXPECT_NO_THROW(parameters.validate());
}

TEST(InformationParameters, RejectsUnusableValues) {
  InformationParameters parameters;
  parameters.quantum = 0.0;
  EXPECT_THROW(parameters.validate(), InvalidInputError);
  parameters = InformationParameters{};
  parameters.axes = {Axis::kX, Axis::kX};
  EXPECT_THROW(parameters.validate(), InvalidInputError);
  parameters = InformationParameters{};
  parameters.window_before = 40;
  EXPECT_THROW(parameters.validate(), InvalidInputError);
}

}  // namespace
}  // namespace showme::infotheory
