// Property test: the O(1) sliding entropies and PairWindow agree with recomputation from
// scratch to 1e-12 over long random streams with gaps, for several seeds.
#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "random_tracks.hpp"
#include "showme/infotheory/element_measures.hpp"
#include "showme/infotheory/entropy.hpp"
#include "showme/infotheory/mutual_information.hpp"
#include "showme/infotheory/pair_window.hpp"
#include "showme/infotheory/sliding_entropy.hpp"

namespace showme::infotheory {
namespace {

constexpr double kTolerance = 1e-12;
constexpr std::uint64_t kSeeds[] = {1, 7, 42, 2024, 987654321};

class SlidingAgreesWithDirect : public ::testing::TestWithParam<std::uint64_t> {};

// A bin stream that wanders (like a quantized random walk) and sometimes jumps far.
std::vector<Bin> wandering_bins(std::uint64_t seed, std::size_t length) {
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<int> step(-1, 1);
  std::uniform_int_distribution<int> jump(-1000, 1000);
  std::uniform_int_distribution<int> percent(0, 99);
  std::vector<Bin> bins(length);
  Bin bin = 0;
  for (Bin& out : bins) {
    bin = percent(random) == 0 ? jump(random) : bin + step(random);
    out = bin;
  }
  return bins;
}

TEST_P(SlidingAgreesWithDirect, EntropyAndJointEntropyOverALongStream) {
  constexpr std::size_t kLength = 200000;
  constexpr std::size_t kWindow = 40;
  const std::vector<Bin> first = wandering_bins(GetParam(), kLength);
  const std::vector<Bin> second = wandering_bins(GetParam() + 1000, kLength);
  SlidingEntropy first_entropy;
  SlidingJointEntropy joint_entropy;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < kLength; ++i) {
    first_entropy.add(first[i]);
    joint_entropy.add(first[i], second[i]);
    if (i >= kWindow) {
      first_entropy.remove(first[i - kWindow]);
      joint_entropy.remove(first[i - kWindow], second[i - kWindow]);
    }
    // Every step early on, then a sample throughout; drift would show up late.
    if (i < 2000 || i % 97 == 0 || i + 1 == kLength) {
      const std::size_t begin = i + 1 >= kWindow ? i + 1 - kWindow : 0;
      const std::span<const Bin> first_window(first.data() + begin, i + 1 - begin);
      const std::span<const Bin> second_window(second.data() + begin, i + 1 - begin);
      ASSERT_NEAR(first_entropy.entropy_bits(), entropy_bits(first_window), kTolerance) << "sample " << i;
      ASSERT_NEAR(joint_entropy.entropy_bits(), joint_entropy_bits(first_window, second_window), kTolerance)
          << "sample " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 3000U);
}

TEST_P(SlidingAgreesWithDirect, EntropyOfALargeWindowWithFewBins) {
  // Counts in the thousands make S = sum c log2 c large, where a plain running sum drifts most.
  constexpr std::size_t kLength = 300000;
  constexpr std::size_t kWindow = 5000;
  std::mt19937_64 random(GetParam());
  std::uniform_int_distribution<Bin> few(0, 3);
  std::vector<Bin> bins(kLength);
  for (Bin& bin : bins) {
    bin = few(random);
  }
  SlidingEntropy entropy;
  for (std::size_t i = 0; i < kLength; ++i) {
    entropy.add(bins[i]);
    if (i >= kWindow) {
      entropy.remove(bins[i - kWindow]);
    }
    if (i % 10007 == 0 || i + 1 == kLength) {
      const std::size_t begin = i + 1 >= kWindow ? i + 1 - kWindow : 0;
      ASSERT_NEAR(entropy.entropy_bits(), entropy_bits(std::span<const Bin>(bins.data() + begin, i + 1 - begin)),
                  kTolerance)
          << "sample " << i;
    }
  }
}

TEST_P(SlidingAgreesWithDirect, PairWindowMutualInformationAndDistance) {
  InformationParameters parameters;
  if (GetParam() % 2 == 0) {
    parameters.axes = {Axis::kX, Axis::kY, Axis::kZ};
  }
  testing::RandomTrackShape shape;
  shape.frames = 6000;
  const Track a = testing::random_track(GetParam(), shape, parameters.max_gap);
  const Track b = testing::random_track(GetParam() + 1, shape, parameters.max_gap);

  PairWindow window(parameters);
  std::deque<std::optional<Eigen::Vector3d>> a_recent;
  std::deque<std::optional<Eigen::Vector3d>> b_recent;
  std::size_t complete_windows = 0;
  std::size_t incomplete_windows = 0;
  for (std::size_t frame = 0; frame < shape.frames; ++frame) {
    const auto a_position = a[frame] ? std::optional<Eigen::Vector3d>(a[frame]->position) : std::nullopt;
    const auto b_position = b[frame] ? std::optional<Eigen::Vector3d>(b[frame]->position) : std::nullopt;
    window.push(a_position, b_position);
    a_recent.push_back(a_position);
    b_recent.push_back(b_position);
    if (a_recent.size() > static_cast<std::size_t>(parameters.window_size)) {
      a_recent.pop_front();
      b_recent.pop_front();
    }

    std::vector<Eigen::Vector3d> a_window;
    std::vector<Eigen::Vector3d> b_window;
    for (std::size_t i = 0; i < a_recent.size(); ++i) {
      if (a_recent[i] && b_recent[i]) {
        a_window.push_back(*a_recent[i]);
        b_window.push_back(*b_recent[i]);
      }
    }
    const bool expect_complete = a_window.size() == static_cast<std::size_t>(parameters.window_size);
    const std::optional<WindowMeasures> measures = window.measures();
    ASSERT_EQ(measures.has_value(), expect_complete) << "frame " << frame;
    if (!measures) {
      ++incomplete_windows;
      continue;
    }
    ++complete_windows;
    ASSERT_NEAR(measures->mutual_information_bits, mutual_information_bits(a_window, b_window, parameters), kTolerance)
        << "frame " << frame;
    ASSERT_NEAR(measures->average_distance, average_distance(a_window, b_window, parameters), kTolerance)
        << "frame " << frame;
  }
  // The stream must exercise both cases, or the test proves little.
  EXPECT_GT(complete_windows, 1000U);
  EXPECT_GT(incomplete_windows, 100U);
}

INSTANTIATE_TEST_SUITE_P(Seeds, SlidingAgreesWithDirect, ::testing::ValuesIn(kSeeds));

}  // namespace
}  // namespace showme::infotheory
