// Hand-worked mutual informations (docs/algorithm.md, "Mutual information"), from scratch and
// from sliding entropies.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "showme/infotheory/entropy.hpp"
#include "showme/infotheory/information_parameters.hpp"
#include "showme/infotheory/mutual_information.hpp"
#include "showme/infotheory/sliding_entropy.hpp"

namespace showme::infotheory {
namespace {

constexpr double kTolerance = 1e-12;

TEST(MutualInformation, OfASignalWithItselfIsItsEntropy) {
  const std::vector<Bin> signal{0, 0, 1, 2, 2, 2, 3, -1, -1, 4};
  EXPECT_NEAR(mutual_information_bits(signal, signal), entropy_bits(signal), kTolerance);
  EXPECT_GT(entropy_bits(signal), 1.0);
}

TEST(MutualInformation, KnownJointCounts) {
  // Eight samples with joint counts (0,0):3, (0,1):1, (1,0):1, (1,1):3.
  // H(X) = H(Y) = 1 bit (4 and 4). H(X,Y) = -2 * 3/8 log2(3/8) - 2 * 1/8 log2(1/8)
  //        = 3/4 * (3 - log2 3) + 3/4 = 3 - 3/4 log2 3.
  // MI = 2 - (3 - 3/4 log2 3) = 3/4 log2 3 - 1 = 0.188721875540867 bits.
  const std::vector<Bin> x{0, 0, 0, 0, 1, 1, 1, 1};
  const std::vector<Bin> y{0, 0, 0, 1, 0, 1, 1, 1};
  const double expected = 0.75 * std::log2(3.0) - 1.0;
  EXPECT_NEAR(expected, 0.188721875540867, 1e-14);
  EXPECT_NEAR(mutual_information_bits(x, y), expected, kTolerance);

  SlidingEntropy sx;
  SlidingEntropy sy;
  SlidingJointEntropy sxy;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx.add(x[i]);
    sy.add(y[i]);
    sxy.add(x[i], y[i]);
  }
  EXPECT_NEAR(sx.entropy_bits() + sy.entropy_bits() - sxy.entropy_bits(), expected, kTolerance);
}

TEST(MutualInformation, IndependentCountsGiveExactlyZero) {
  // Y constant: H(Y) = 0 and H(X,Y) has X's counts, so MI is 0 to the bit, not just nearly.
  const std::vector<Bin> x{3, 1, 4, 1, 5, 9, 2, 6};
  const std::vector<Bin> y(8, 0);
  EXPECT_EQ(mutual_information_bits(x, y), 0.0);
}

TEST(MutualInformation, OfElementsSumsOverTheAxes) {
  // a moves along x through four bins while b copies the x bin, y constant for both:
  // MI over {x, y} = (2 + 2 - 2) + (0 + 0 - 0) = 2 bits. With z, which a varies independently
  // of a constant b, nothing is added.
  const std::vector<Eigen::Vector3d> a{{0.005, 0.5, 0.0}, {0.015, 0.5, 0.3}, {0.025, 0.5, 0.0}, {0.035, 0.5, 0.3}};
  const std::vector<Eigen::Vector3d> b{
      {-0.105, -0.2, 0.1}, {-0.095, -0.2, 0.1}, {-0.085, -0.2, 0.1}, {-0.075, -0.2, 0.1}};
  InformationParameters parameters;
  EXPECT_NEAR(mutual_information_bits(a, b, parameters), 2.0, kTolerance);
  parameters.axes = {Axis::kX, Axis::kY, Axis::kZ};
  EXPECT_NEAR(mutual_information_bits(a, b, parameters), 2.0, kTolerance);
}

}  // namespace
}  // namespace showme::infotheory
