// Readings of a process from /proc, taken when due, and the memory trend fitted to them; the
// latency window's means and shares of them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <vector>

#include "showme/bench/latency_window.hpp"
#include "showme/bench/process_usage.hpp"

namespace showme::testing {
namespace {

using namespace showme::bench;

TEST(ProcessUsage, ReadsThisProcess) {
  const auto rss = resident_bytes(getpid());
  ASSERT_TRUE(rss);
  EXPECT_GT(*rss, 1e5);  // a GoogleTest binary holds more than 100 kB
  const auto cpu = cpu_seconds(getpid());
  ASSERT_TRUE(cpu);
  EXPECT_GE(*cpu, 0.0);
  EXPECT_FALSE(cpu_model_name().empty());
}

TEST(ProcessUsage, NothingOfAProcessThatIsNotThere) {
  EXPECT_EQ(resident_bytes(-5), std::nullopt);
  EXPECT_EQ(cpu_seconds(-5), std::nullopt);
}

TEST(ProcessSampler, TakesAReadingWhenOneIsDue) {
  ProcessSampler sampler(getpid(), 2.0);
  for (const double now_s : {0.0, 0.5, 1.9, 2.0, 2.1, 4.5, 5.0, 6.0}) sampler.poll(now_s);
  // Due at 0, 2, 4 and 6: a reading late by half a second is not made up for.
  ASSERT_EQ(sampler.samples().size(), 4U);
  EXPECT_EQ(sampler.samples()[0].t_s, 0.0);
  EXPECT_EQ(sampler.samples()[1].t_s, 2.0);
  EXPECT_EQ(sampler.samples()[2].t_s, 4.5);
  EXPECT_EQ(sampler.samples()[3].t_s, 6.0);
}

TEST(RssSlope, FitsALineThroughTheSamplesInTheRange) {
  // 100 MB growing by 1 MB/s, one sample out of range that would bend the line.
  const std::vector<ProcessSample> samples{
      {0.0, 100e6, 0.0}, {1.0, 101e6, 0.0}, {2.0, 102e6, 0.0}, {3.0, 103e6, 0.0}, {10.0, 0.0, 0.0}};
  EXPECT_DOUBLE_EQ(rss_slope(samples, 0.0, 3.0), 1e6);
  // Samples 1, 3 and 2 MB at 0, 1, 2 s: sums n 3, t 3, b 6, tt 5, tb 7, so (3*7 - 3*6) / (3*5 - 9) = 0.5 MB/s.
  const std::vector<ProcessSample> scattered{{0.0, 1e6, 0.0}, {1.0, 3e6, 0.0}, {2.0, 2e6, 0.0}};
  EXPECT_DOUBLE_EQ(rss_slope(scattered, 0.0, 2.0), 0.5e6);
  EXPECT_TRUE(std::isnan(rss_slope(samples, 5.0, 9.0)));    // none
  EXPECT_TRUE(std::isnan(rss_slope(samples, 10.0, 10.0)));  // one
}

TEST(LatencyWindow, RatesMeansAndTheCpuShareOfItsReadings) {
  LatencyWindow window;
  window.begin_s = 10.0;
  window.end_s = 14.0;
  window.frames_sent = 120;
  window.graphs_arrived = 6;
  EXPECT_TRUE(window.holds(10.0));
  EXPECT_FALSE(window.holds(14.0));  // the boundary belongs to the next window
  EXPECT_DOUBLE_EQ(window.frames_per_s(), 30.0);
  EXPECT_DOUBLE_EQ(window.graphs_per_s(), 1.5);
  EXPECT_TRUE(std::isnan(window.rss_mean()));
  EXPECT_TRUE(std::isnan(window.cpu_share()));
  window.add_samples({{9.0, 1e6, 0.0}, {10.0, 2e6, 1.0}, {12.0, 4e6, 1.5}, {13.0, 6e6, 2.5}, {14.0, 8e6, 3.0}});
  ASSERT_EQ(window.samples.size(), 3U);  // 10, 12 and 13 s
  EXPECT_DOUBLE_EQ(window.rss_mean(), 4e6);
  EXPECT_DOUBLE_EQ(window.cpu_share(), 0.5);  // 1.5 CPU seconds over 3 s
}

}  // namespace
}  // namespace showme::testing
