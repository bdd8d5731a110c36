#include "showme/bench/latency_window.hpp"

#include <cmath>

namespace showme::bench {

double LatencyWindow::rss_mean() const {
  double sum = 0.0;
  for (double bytes : rss_bytes) sum += bytes;
  return rss_bytes.empty() ? std::nan("") : sum / static_cast<double>(rss_bytes.size());
}

double LatencyWindow::cpu_share() const {
  if (samples.size() < 2) return std::nan("");
  return (samples.back().cpu_s - samples.front().cpu_s) / (samples.back().t_s - samples.front().t_s);
}

void LatencyWindow::add_samples(const std::vector<ProcessSample>& all) {
  for (const auto& sample : all) {
    if (!holds(sample.t_s)) continue;
    rss_bytes.push_back(sample.rss_bytes);
    samples.push_back(sample);
  }
}

}  // namespace showme::bench
