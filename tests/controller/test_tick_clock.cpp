// The controller service's real-time clock on time points the test makes up (no wall clock): the
// ticks due at each moment, late wake-ups stepping the missed ticks at once, and topics published
// at lower rates landing on the right ticks without bursts after a late wake-up.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#include "showme/controller/tick_clock.hpp"
#include "showme/core/error.hpp"

namespace showme::controller {
namespace {

using namespace std::chrono_literals;
using Clock = TickClock::Clock;

const Clock::time_point kStart = Clock::time_point{} + 1000s;

TEST(TickClock, HandsOutEachTickOnceWhenItIsDue) {
  TickClock clock(kStart);
  EXPECT_EQ(clock.next_due(), kStart + 1ms);
  EXPECT_EQ(clock.take_due(kStart - 5ms), 0u) << "before the start";
  EXPECT_EQ(clock.take_due(kStart), 0u) << "tick 1 is due 1 ms after the start";
  EXPECT_EQ(clock.take_due(kStart + 999us), 0u);
  EXPECT_EQ(clock.take_due(kStart + 1ms), 1u);
  EXPECT_EQ(clock.take_due(kStart + 1ms), 0u) << "handed out once";
  EXPECT_EQ(clock.next_due(), kStart + 2ms);
  // A loop waking on time, 1000 ticks: every one handed out once, no overrun.
  for (int k = 2; k <= 1000; ++k) ASSERT_EQ(clock.take_due(kStart + k * 1ms + 20us), 1u) << "tick " << k;
  EXPECT_EQ(clock.ticks(), 1000u);
  EXPECT_EQ(clock.overruns(), 0u);
  EXPECT_EQ(clock.late_ticks(), 0u);
}

TEST(TickClock, ALateWakeUpGetsEveryMissedTickAtOnceAndIsCounted) {
  TickClock clock(kStart);
  ASSERT_EQ(clock.take_due(kStart + 1ms), 1u);
  // Descheduled for 7.5 ms: ticks 2..8 are due, seven at once, six of them late.
  EXPECT_EQ(clock.take_due(kStart + 8500us), 7u);
  EXPECT_EQ(clock.ticks(), 8u) << "simulated time keeps to wall time";
  EXPECT_EQ(clock.overruns(), 1u);
  EXPECT_EQ(clock.late_ticks(), 6u);
  EXPECT_EQ(clock.next_due(), kStart + 9ms) << "the schedule does not slip";
  EXPECT_EQ(clock.take_due(kStart + 9ms), 1u);
  EXPECT_EQ(clock.take_due(kStart + 12ms), 3u);
  EXPECT_EQ(clock.overruns(), 2u);
  EXPECT_EQ(clock.late_ticks(), 8u);
}

TEST(TickClock, OtherPeriods) {
  TickClock clock(kStart, 250us);
  EXPECT_EQ(clock.take_due(kStart + 1ms), 4u);
  EXPECT_EQ(clock.next_due(), kStart + 1250us);
  EXPECT_THROW(TickClock(kStart, 0ms), InvalidInputError);
  EXPECT_THROW(TickClock(kStart, -1ms), InvalidInputError);
}

std::vector<std::uint64_t> publication_ticks(PublishRate rate, std::uint64_t last_tick, std::uint64_t stride = 1) {
  std::vector<std::uint64_t> ticks;
  for (std::uint64_t tick = 0; tick <= last_tick; tick += stride) {
    if (rate.due(tick)) ticks.push_back(tick);
  }
  return ticks;
}

TEST(PublishRate, LandsOnTheFirstTickAtOrAfterEachPublicationTime) {
  // 100 Hz on 1 ms ticks: every 10th tick exactly, although 1 / (100 * 0.001) rounds.
  std::vector<std::uint64_t> expected;
  for (std::uint64_t k = 0; k <= 100; ++k) expected.push_back(10 * k);
  EXPECT_EQ(publication_ticks(PublishRate(100.0), 1000), expected);
  // 30 Hz: k / 30 s rounded up to a tick, 30 per simulated second.
  const auto thirty = publication_ticks(PublishRate(30.0), 1000);
  ASSERT_EQ(thirty.size(), 31u);
  for (std::size_t k = 0; k < thirty.size(); ++k) {
    const double time = static_cast<double>(k) / 30.0;
    EXPECT_GE(static_cast<double>(thirty[k]) * 0.001 + 1e-12, time) << "publication " << k;
    EXPECT_LT(static_cast<double>(thirty[k]) * 0.001, time + 0.001) << "publication " << k;
  }
  // 1 kHz: every tick.
  EXPECT_EQ(publication_ticks(PublishRate(1000.0), 50).size(), 51u);
}

TEST(PublishRate, ASkippedStretchGivesOnePublicationNotABurst) {
  PublishRate rate(100.0);
  EXPECT_TRUE(rate.due(0));
  EXPECT_FALSE(rate.due(9));
  // The loop stepped 45 ticks at once: publications at 10..40 were missed; one now, the next at 50.
  EXPECT_TRUE(rate.due(45));
  EXPECT_FALSE(rate.due(46));
  EXPECT_FALSE(rate.due(49));
  EXPECT_TRUE(rate.due(50));
  // Stepping 7 ticks at a time: each publication at the first tick past its time.
  EXPECT_EQ(publication_ticks(PublishRate(100.0), 70, 7), (std::vector<std::uint64_t>{0, 14, 21, 35, 42, 56, 63, 70}));
}

TEST(PublishRate, RefusesRatesThatAreNotPositive) {
  EXPECT_THROW(PublishRate(0.0), InvalidInputError);
  EXPECT_THROW(PublishRate(-30.0), InvalidInputError);
  EXPECT_THROW(PublishRate(std::nan("")), InvalidInputError);
  EXPECT_THROW(PublishRate(30.0, 0.0), InvalidInputError);
}

}  // namespace
}  // namespace showme::controller
