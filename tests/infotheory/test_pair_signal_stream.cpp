// The signals.csv rows from the streaming computation (PairSignalStream, SignalComputer) agree
// with the from-scratch reference to 1e-12, and come out with the documented latency.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "random_tracks.hpp"
#include "showme/infotheory/pair_signal_stream.hpp"
#include "showme/infotheory/signal_computer.hpp"

namespace showme::infotheory {
namespace {

constexpr double kTolerance = 1e-12;
constexpr std::uint64_t kSeeds[] = {5, 17, 31337};

class StreamAgreesWithDirect : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(StreamAgreesWithDirect, EveryRowOfARandomScene) {
  InformationParameters parameters;
  testing::RandomTrackShape shape;
  shape.frames = 2500;
  shape.gap_start_probability = 0.004;
  // A slow pair too, so that d_avg stays within a few bins and h_d is not always log2 of the
  // window.
  std::vector<NamedTrack> hands{{"left", testing::random_track(GetParam(), shape, 10)}};
  shape.step_metres = 0.0008;
  hands.push_back({"right", testing::random_track(GetParam() + 1, shape, 10)});
  std::vector<NamedTrack> objects{{"cup", testing::random_track(GetParam() + 2, shape, 10)},
                                  {"tray", testing::random_track(GetParam() + 3, shape, 10)},
                                  {"box", testing::random_track(GetParam() + 4, shape, 10)}};

  const std::vector<SignalRow> streamed = compute_signals(hands, objects, parameters);
  const std::vector<SignalRow> direct = compute_signals_direct(hands, objects, parameters);
  ASSERT_EQ(streamed.size(), direct.size());
  ASSERT_GT(streamed.size(), 5000U);
  std::size_t varied_distance_entropy = 0;
  for (std::size_t i = 0; i < streamed.size(); ++i) {
    // Same order, too: frame, then pair.
    ASSERT_EQ(streamed[i].frame, direct[i].frame) << "row " << i;
    ASSERT_EQ(streamed[i].a, direct[i].a) << "row " << i;
    ASSERT_EQ(streamed[i].b, direct[i].b) << "row " << i;
    EXPECT_NEAR(streamed[i].average_distance, direct[i].average_distance, kTolerance);
    EXPECT_NEAR(streamed[i].mutual_information_bits, direct[i].mutual_information_bits, kTolerance);
    EXPECT_NEAR(streamed[i].distance_entropy_bits, direct[i].distance_entropy_bits, kTolerance);
    if (direct[i].distance_entropy_bits > 0.0 && direct[i].distance_entropy_bits < 3.0) {
      ++varied_distance_entropy;
    }
  }
  EXPECT_GT(varied_distance_entropy, 100U);
}

INSTANTIATE_TEST_SUITE_P(Seeds, StreamAgreesWithDirect, ::testing::ValuesIn(kSeeds));

TEST(SignalPairs, HandObjectThenObjectPairsWithSortedNames) {
  const std::vector<std::string> hands{"hand"};
  const std::vector<std::string> objects{"cup", "tray", "box"};
  const std::vector<ElementPair> pairs = signal_pairs(hands, objects);
  const std::vector<std::pair<std::string, std::string>> expected{{"hand", "cup"}, {"hand", "tray"}, {"hand", "box"},
                                                                  {"cup", "tray"}, {"box", "cup"},   {"box", "tray"}};
  ASSERT_EQ(pairs.size(), expected.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    EXPECT_EQ(pairs[i].a, expected[i].first);
    EXPECT_EQ(pairs[i].b, expected[i].second);
  }
  EXPECT_EQ(pairs[4].kind, PairKind::kOO);
  EXPECT_EQ(pairs[4].a_index, 0U);  // cup, although written second
  EXPECT_EQ(pairs[4].b_index, 2U);
}

TEST(PairSignalStream, LatencyOfWindowsAndRows) {
  const InformationParameters parameters;
  PairSignalStream stream(parameters);
  const Eigen::Vector3d a(0.0, 0.0, 0.0);
  const Eigen::Vector3d b(0.3, 0.4, 0.0);
  std::vector<PairSignal> rows;
  for (Frame frame = 0; frame < 100; ++frame) {
    stream.push(a, b);
    // The window of frame k closes when frame k + 19 arrives; frames before 20 have none.
    if (frame >= 39) {
      ASSERT_TRUE(stream.latest_window().has_value()) << frame;
      EXPECT_EQ(*stream.latest_window_frame(), frame - 19);
      EXPECT_DOUBLE_EQ(stream.latest_window()->average_distance, 0.5);
    } else {
      EXPECT_FALSE(stream.latest_window().has_value()) << frame;
    }
    // h_d of frame k is final once d_avg(k + 19) is known, i.e. at frame k + 38.
    for (const PairSignal& row : stream.take_ready()) {
      EXPECT_EQ(row.frame, frame - 38);
      rows.push_back(row);
    }
  }
  EXPECT_EQ(rows.size(), 100U - 38U - 20U);
  stream.finish();
  const std::vector<PairSignal> flushed = stream.take_ready();
  ASSERT_EQ(flushed.size(), 19U);  // frames 62 ... 80: the last with a full window is 80
  EXPECT_EQ(flushed.back().frame, 80);
  EXPECT_EQ(flushed.back().distance_entropy_bits, 0.0);
}

TEST(PairSignalStream, StreamShorterThanAWindowHasNoRows) {
  PairSignalStream stream(InformationParameters{});
  for (int frame = 0; frame < 39; ++frame) {
    stream.push(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  }
  stream.finish();
  EXPECT_TRUE(stream.take_ready().empty());
}

TEST(PairSignalStream, AMissingFrameRemovesEveryWindowContainingIt) {
  PairSignalStream stream(InformationParameters{});
  for (Frame frame = 0; frame < 120; ++frame) {
    const std::optional<Eigen::Vector3d> a =
        frame == 60 ? std::nullopt : std::optional<Eigen::Vector3d>(Eigen::Vector3d::Zero());
    stream.push(a, Eigen::Vector3d(0.1 + 0.001 * static_cast<double>(frame), 0.0, 0.0));
  }
  stream.finish();
  std::vector<Frame> frames;
  for (const PairSignal& row : stream.take_ready()) {
    frames.push_back(row.frame);
  }
  // Windows of k hold k - 20 ... k + 19: frame 60 is in those of 41 ... 80.
  std::vector<Frame> expected;
  for (Frame k = 20; k <= 100; ++k) {
    if (k < 41 || k > 80) {
      expected.push_back(k);
    }
  }
  EXPECT_EQ(frames, expected);
}

}  // namespace
}  // namespace showme::infotheory
