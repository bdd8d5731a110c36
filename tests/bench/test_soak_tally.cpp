// The soak's counts, latencies and verdicts on a hand-made run: three demonstrations, two of them
// ended, against an offline analysis of two graphs, with a lag of one frame.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "showme/bench/soak_tally.hpp"

namespace showme::testing {
namespace {

using namespace showme::bench;

std::map<GraphKey, SceneGraph> two_offline_graphs() {
  std::map<GraphKey, SceneGraph> expected;
  expected[{0, "h"}] = SceneGraph{};
  expected[{2, "h"}] = SceneGraph{};
  return expected;
}

LatencyWindow window(double begin_s, double end_s) {
  LatencyWindow result;
  result.begin_s = begin_s;
  result.end_s = end_s;
  return result;
}

struct SoakRun {
  std::vector<SentDemonstration> sent{
      {"soak_1", 1, {0.0, 1.0, 2.0, 3.0}, true},  // frames 0, 1, 2 and the end of stream
      {"soak_2", 2, {0.5, 1.0, 1.5, 2.5}, true},  // nothing arrives for it
      {"soak_3", 1, {3.0}, false},                // still playing: its frames count, nothing else
  };
  SoakReceived received;
  SoakRun() {
    received.graphs["soak_1"][{0, "h"}] = {1.5, true, 1};
    received.graphs["soak_1"][{2, "h"}] = {3.25, false, 2};  // its last copy differs
    received.graphs["soak_1"][{5, "h"}] = {3.5, true, 1};    // not in the offline analysis
    received.plans["soak_1"] = {3.6, true};
  }
};

TEST(SoakTally, CountsWhatArrivedAgainstWhatWasSent) {
  const SoakRun run;
  LatencyWindow first = window(0.0, 2.0);
  LatencyWindow last = window(2.0, 4.0);
  const SoakTally tally = tally_soak(run.sent, run.received, two_offline_graphs(), 1, first, last);
  EXPECT_EQ(tally.frames_sent, 9U);
  EXPECT_EQ(tally.demonstrations_ended, 2U);
  EXPECT_EQ(tally.graphs_expected, 4U);  // two for each ended demonstration
  EXPECT_EQ(tally.graphs_received, 3U);
  EXPECT_EQ(tally.graphs_unexpected, 1U);
  EXPECT_EQ(tally.graphs_missing, 2U);  // soak_2's
  EXPECT_EQ(tally.graphs_differing, 1U);
  EXPECT_EQ(tally.plans_missing, 1U);
  EXPECT_EQ(tally.plans_differing, 0U);
  // Frame 0 is released by frame 1 (sent at 1.0 s): 0.5 s beyond the lag, 1.5 s from its own send.
  // Frame 2 is released by the end of stream (3.0 s): 0.25 s beyond, 1.25 s from its own (2.0 s).
  EXPECT_EQ(tally.all_beyond_lag_s, (std::vector<double>{0.5, 0.25}));
  EXPECT_EQ(tally.all_latency_s, (std::vector<double>{1.5, 1.25}));
  EXPECT_EQ(first.latency_beyond_lag_s, (std::vector<double>{0.5}));
  EXPECT_EQ(last.latency_beyond_lag_s, (std::vector<double>{0.25}));
  EXPECT_EQ(last.latency_s, (std::vector<double>{1.25}));
  EXPECT_EQ(first.frames_sent, 5U);  // 0.0, 1.0 and 0.5, 1.0, 1.5
  EXPECT_EQ(last.frames_sent, 4U);   // 2.0, 3.0 and 2.5 and soak_3's 3.0
  EXPECT_EQ(first.graphs_arrived, 1U);
  EXPECT_EQ(last.graphs_arrived, 2U);
  // Ended between the windows' middles (1.0 s and 3.0 s): soak_2 at 2.5 s; soak_1's 3.0 s is not.
  EXPECT_EQ(tally.ended_between, 1.0);
}

TEST(SoakVerdict, ALostSampleFailsEvenWhenNotJudged) {
  const SoakRun run;
  LatencyWindow first = window(0.0, 2.0);
  LatencyWindow last = window(2.0, 4.0);
  const SoakTally tally = tally_soak(run.sent, run.received, two_offline_graphs(), 1, first, last);
  const SoakVerdict verdict = judge_soak(tally, first, last, 2.0, 30.0);
  EXPECT_EQ(verdict.first_median_s, 0.5);
  EXPECT_EQ(verdict.last_median_s, 0.25);
  EXPECT_EQ(verdict.behind_bound_s, 1.5);  // three times the first median, longer than a frame
  EXPECT_FALSE(verdict.behind);
  EXPECT_TRUE(verdict.lost);
  EXPECT_TRUE(verdict.wrong);
  EXPECT_FALSE(verdict.judged);
  EXPECT_TRUE(std::isnan(verdict.rss_ratio));  // no readings
  EXPECT_FALSE(verdict.flat);
  EXPECT_TRUE(verdict.failed());
}

TEST(SoakVerdict, FullWindowsJudgeTheLagAndTheMemory) {
  SoakTally clean;
  LatencyWindow first = window(0.0, 60.0);
  LatencyWindow last = window(60.0, 120.0);
  first.latency_beyond_lag_s = {0.010, 0.020, 0.030};
  last.latency_beyond_lag_s = {0.040, 0.050, 0.200};
  first.rss_bytes = {100e6, 100e6};
  last.rss_bytes = {120e6, 130e6};
  SoakVerdict verdict = judge_soak(clean, first, last, 60.0, 30.0);
  // The first median (20 ms) is under a frame (33.3 ms): the bound is three frames, 100 ms.
  EXPECT_DOUBLE_EQ(verdict.behind_bound_s, 0.1);
  EXPECT_FALSE(verdict.behind);  // median 50 ms
  EXPECT_DOUBLE_EQ(verdict.rss_ratio, 1.25);
  EXPECT_TRUE(verdict.flat);  // 1.25 is within the bound
  EXPECT_TRUE(verdict.judged);
  EXPECT_FALSE(verdict.failed());

  last.latency_beyond_lag_s.clear();  // nothing measured in the last window: behind
  last.rss_bytes = {130e6};
  verdict = judge_soak(clean, first, last, 60.0, 30.0);
  EXPECT_TRUE(verdict.behind);
  EXPECT_FALSE(verdict.flat);
  EXPECT_TRUE(verdict.failed());
}

}  // namespace
}  // namespace showme::testing
