// The soak's load sender on a three-frame demonstration at 1 kHz, traced tick by tick: when each
// slot starts, which names it plays, and that the demonstrations running at the end are finished.
#include <gtest/gtest.h>

#include <map>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

#include "showme/bench/demonstration_player.hpp"

namespace showme::testing {
namespace {

using bench::DemonstrationPlayer;

std::vector<FramePoses> three_frames() {
  std::vector<FramePoses> frames(3);
  for (std::size_t i = 0; i < frames.size(); ++i) frames[i].frame = i;
  frames.back().end_of_stream = true;
  return frames;
}

struct Trace {
  std::vector<std::pair<std::size_t, std::string>> sends;  // slot, demonstration: frame by frame
  std::vector<std::pair<std::size_t, std::string>> ends;
};

TEST(DemonstrationPlayer, StaggersTheSlotsAndFinishesWhatRunsAtTheEnd) {
  const auto frames = three_frames();
  Trace trace;
  // New demonstrations start until tick 10 (10 ms at 1 kHz).
  DemonstrationPlayer player(
      {2, 1000.0, 10.0 / 60'000.0, "soak_"}, frames,
      [&](std::size_t slot, const FramePoses& frame) { trace.sends.emplace_back(slot, frame.demonstration); },
      [&](std::size_t slot, const FramePoses& end) {
        EXPECT_TRUE(end.end_of_stream);
        trace.ends.emplace_back(slot, end.demonstration);
      });
  std::stop_source never;
  player.run(never.get_token(), DemonstrationPlayer::Clock::now());

  // Slot 1 starts half a pass (3 * 1 / 2 = tick 1) after slot 0; each starts its next
  // demonstration on the tick after its end of stream; at tick 10 slot 1 is idle and stops, slot 0
  // plays soak_7 (started at tick 9) to its end.
  const auto sent = player.sent();
  ASSERT_EQ(sent.size(), 7U);
  const std::vector<int> slots{1, 2, 1, 2, 1, 2, 1};
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_EQ(sent[i].name, "soak_" + std::to_string(i + 1));
    EXPECT_EQ(sent[i].slot, slots[i]);
    EXPECT_TRUE(sent[i].ended);
    ASSERT_EQ(sent[i].sent_s.size(), 3U);
    EXPECT_LE(sent[i].sent_s[0], sent[i].sent_s[1]);
    EXPECT_LE(sent[i].sent_s[1], sent[i].sent_s[2]);
  }
  EXPECT_EQ(player.frames_sent(), 21U);
  EXPECT_EQ(player.ended(), 7U);
  ASSERT_EQ(trace.sends.size(), 21U);
  // Tick 1: slot 0's second frame, then slot 1's first.
  EXPECT_EQ(trace.sends[0], std::make_pair(std::size_t{0}, std::string("soak_1")));
  EXPECT_EQ(trace.sends[1], std::make_pair(std::size_t{0}, std::string("soak_1")));
  EXPECT_EQ(trace.sends[2], std::make_pair(std::size_t{1}, std::string("soak_2")));
  const std::vector<std::pair<std::size_t, std::string>> ends{
      {0, "soak_1"}, {1, "soak_2"}, {0, "soak_3"}, {1, "soak_4"}, {0, "soak_5"}, {1, "soak_6"}, {0, "soak_7"}};
  EXPECT_EQ(trace.ends, ends);
  EXPECT_GE(player.max_late_s(), 0.0);
}

TEST(DemonstrationPlayer, SendsNothingOnceStopped) {
  const auto frames = three_frames();
  std::size_t sends = 0;
  DemonstrationPlayer player(
      {4, 1000.0, 1.0, "soak_"}, frames, [&](std::size_t, const FramePoses&) { ++sends; },
      [](std::size_t, const FramePoses&) {});
  std::stop_source stop;
  stop.request_stop();
  player.run(stop.get_token(), DemonstrationPlayer::Clock::now());
  EXPECT_EQ(sends, 0U);
  EXPECT_TRUE(player.sent().empty());
}

}  // namespace
}  // namespace showme::testing
