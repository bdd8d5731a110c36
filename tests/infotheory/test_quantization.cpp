// Bins (docs/algorithm.md, "Quantisation"), floor(v / q) in IEEE double: the expected values are what double division
// gives, including where it differs from the decimal intuition.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "showme/core/error.hpp"
#include "showme/infotheory/quantization.hpp"

namespace showme::infotheory {
namespace {

constexpr double kQuantum = 0.01;

TEST(Quantization, NegativeCoordinatesRoundTowardMinusInfinity) {
  // -0.001 / 0.01 = -0.1: just below zero falls in bin -1, not 0 (floor, not truncation).
  EXPECT_EQ(quantize(-0.001, kQuantum), -1);
  // -0.01 / 0.01 is exactly -1.0 in double.
  EXPECT_EQ(quantize(-0.01, kQuantum), -1);
  // -0.1 / 0.01 = -10.0 and -0.3 / 0.01 = -30.0 exactly.
  EXPECT_EQ(quantize(-0.1, kQuantum), -10);
  EXPECT_EQ(quantize(-0.3, kQuantum), -30);
  // -0.07 / 0.01 = -7.000000000000001, so the floor is -8.
  EXPECT_EQ(quantize(-0.07, kQuantum), -8);
}

TEST(Quantization, DoubleDivisionDecidesBinEdges) {
  // 0.03 / 0.01 rounds to exactly 3.0 in double.
  EXPECT_EQ(quantize(0.03, kQuantum), 3);
  // 0.07 / 0.01 = 7.000000000000001: bin 7.
  EXPECT_EQ(quantize(0.07, kQuantum), 7);
  // 0.29 / 0.01 = 28.999999999999996 and 0.57 / 0.01 = 56.99999999999999: the decimal value
  // lies on an edge, the double quotient just below it.
  EXPECT_EQ(quantize(0.29, kQuantum), 28);
  EXPECT_EQ(quantize(0.57, kQuantum), 56);
  EXPECT_EQ(quantize(0.1, kQuantum), 10);
}

TEST(Quantization, ZeroOfEitherSignIsBinZero) {
  EXPECT_EQ(quantize(0.0, kQuantum), 0);
  EXPECT_EQ(quantize(-0.0, kQuantum), 0);
  EXPECT_EQ(quantize(0.0099999, kQuantum), 0);
}

TEST(Quantization, OtherQuantum) {
  EXPECT_EQ(quantize(0.25, 0.1), 2);
  EXPECT_EQ(quantize(-0.25, 0.1), -3);
}

TEST(Quantization, RejectsValuesWithoutABin) {
  EXPECT_THROW((void)quantize(std::numeric_limits<double>::quiet_NaN(), kQuantum), InvalidInputError);
  EXPECT_THROW((void)quantize(std::numeric_limits<double>::infinity(), kQuantum), InvalidInputError);
  EXPECT_THROW((void)quantize(1e300, kQuantum), InvalidInputError);
  // A NaN is also a showme::Error, which is what mains catch.
  EXPECT_THROW((void)quantize(std::nan(""), kQuantum), Error);
}

}  // namespace
}  // namespace showme::infotheory
