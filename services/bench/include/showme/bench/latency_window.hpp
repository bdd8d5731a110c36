// A window of a benchmark's run, the unit in which its first minute is the baseline of its last:
// the latencies of what was released in it, what arrived and was sent in it, and the readings of
// the service taken in it, with the rates and means a report gives of them.
#pragma once

#include <cstddef>
#include <vector>

#include "showme/bench/process_usage.hpp"

namespace showme::bench {

struct LatencyWindow {
  double begin_s{0.0};
  double end_s{0.0};
  std::vector<double> latency_beyond_lag_s;  // graphs whose releasing frame was sent in the window
  std::vector<double> latency_s;             // the same graphs, from their own frame's send
  std::size_t graphs_arrived{0};             // first arrivals in the window
  std::size_t frames_sent{0};
  std::vector<double> rss_bytes;
  std::vector<ProcessSample> samples;

  // [begin_s, end_s): a time on the boundary belongs to the later window.
  [[nodiscard]] bool holds(double t_s) const { return t_s >= begin_s && t_s < end_s; }
  [[nodiscard]] double seconds() const { return end_s - begin_s; }
  [[nodiscard]] double graphs_per_s() const { return static_cast<double>(graphs_arrived) / seconds(); }
  [[nodiscard]] double frames_per_s() const { return static_cast<double>(frames_sent) / seconds(); }
  // NaN without a reading.
  [[nodiscard]] double rss_mean() const;
  // The service's CPU time over the window's wall time between its first and last reading: 1.0
  // is one core busy all the time. NaN with fewer than two readings.
  [[nodiscard]] double cpu_share() const;
  // Takes the readings that fall in the window.
  void add_samples(const std::vector<ProcessSample>& all);
};

}  // namespace showme::bench
