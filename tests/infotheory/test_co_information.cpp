// Co-information (docs/algorithm.md, "Co-information") on triples whose value is known by hand.
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "showme/core/error.hpp"
#include "showme/infotheory/co_information.hpp"
#include "showme/infotheory/entropy.hpp"
#include "showme/infotheory/mutual_information.hpp"

namespace showme::infotheory {
namespace {

constexpr double kTolerance = 1e-12;

TEST(CoInformation, XorOfTwoFairBitsIsMinusOneBit) {
  // All four (x, y) once, z = x xor y. Singles: 1 bit each; pairs: 2 bits each; triple: 2 bits.
  // I(X;Y;Z) = 3 * 1 - 3 * 2 + 2 = -1: each pair is independent, but two decide the third.
  const std::vector<Bin> x{0, 0, 1, 1};
  const std::vector<Bin> y{0, 1, 0, 1};
  const std::vector<Bin> z{0, 1, 1, 0};
  const std::vector<std::span<const Bin>> variables{x, y, z};
  EXPECT_NEAR(co_information_bits(variables), -1.0, kTolerance);
}

TEST(CoInformation, ThreeCopiesShareTheirEntropy) {
  // X = Y = Z: every joint entropy equals H(X), so I = (3 - 3 + 1) H(X) = H(X) > 0.
  const std::vector<Bin> x{0, 1, 1, 2, 2, 2, 2, 5};
  const std::vector<std::span<const Bin>> variables{x, x, x};
  EXPECT_NEAR(co_information_bits(variables), entropy_bits(x), kTolerance);
  EXPECT_GT(co_information_bits(variables), 1.0);
}

TEST(CoInformation, OfTwoVariablesIsMutualInformation) {
  const std::vector<Bin> x{0, 0, 0, 0, 1, 1, 1, 1};
  const std::vector<Bin> y{0, 0, 0, 1, 0, 1, 1, 1};
  const std::vector<std::span<const Bin>> variables{x, y};
  EXPECT_NEAR(co_information_bits(variables), mutual_information_bits(x, y), kTolerance);
}

TEST(CoInformation, FourCopiesFollowTheAlternatingSum) {
  // n = 4 identical variables: sum over k of (-1)^(k+1) C(4, k) = 4 - 6 + 4 - 1 = 1 times H.
  const std::vector<Bin> x{0, 1, 2, 3};
  const std::vector<std::span<const Bin>> variables{x, x, x, x};
  EXPECT_NEAR(co_information_bits(variables), 2.0, kTolerance);
}

TEST(CoInformation, OfElementsIsPerAxisAndSummed) {
  // x coordinates form the XOR triple (bins 0/1), y coordinates are three copies of a fair bit
  // (y bins 0 or 5): -1 + 1 = 0 over {x, y}; -1 alone when only x is used.
  const std::vector<Eigen::Vector3d> a{{0.001, 0.001, 0}, {0.001, 0.051, 0}, {0.011, 0.001, 0}, {0.011, 0.051, 0}};
  const std::vector<Eigen::Vector3d> b{{0.001, 0.001, 0}, {0.011, 0.051, 0}, {0.001, 0.001, 0}, {0.011, 0.051, 0}};
  const std::vector<Eigen::Vector3d> c{{0.001, 0.001, 0}, {0.011, 0.051, 0}, {0.011, 0.001, 0}, {0.001, 0.051, 0}};
  const std::vector<std::span<const Eigen::Vector3d>> elements{a, b, c};
  InformationParameters parameters;
  EXPECT_NEAR(co_information_bits(elements, parameters), 0.0, kTolerance);
  parameters.axes = {Axis::kX};
  EXPECT_NEAR(co_information_bits(elements, parameters), -1.0, kTolerance);
}

TEST(CoInformation, RejectsUnusableInput) {
  const std::vector<Bin> x{0, 1};
  const std::vector<Bin> shorter{0};
  const std::vector<std::span<const Bin>> one{x};
  const std::vector<std::span<const Bin>> unequal{x, x, shorter};
  EXPECT_THROW((void)co_information_bits(one), InvalidInputError);
  EXPECT_THROW((void)co_information_bits(unequal), InvalidInputError);
}

}  // namespace
}  // namespace showme::infotheory
