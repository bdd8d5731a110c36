#include "showme/bench/soak_tally.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "showme/bench/percentile.hpp"

namespace showme::bench {

SoakTally tally_soak(const std::vector<SentDemonstration>& sent, const SoakReceived& received,
                     const std::map<GraphKey, SceneGraph>& expected, std::uint64_t lag, LatencyWindow& first,
                     LatencyWindow& last) {
  SoakTally tally;
  for (const auto& demonstration : sent) {
    tally.frames_sent += demonstration.sent_s.size();
    for (const double t_s : demonstration.sent_s) {
      for (LatencyWindow* window : {&first, &last}) window->frames_sent += window->holds(t_s) ? 1 : 0;
    }
    if (!demonstration.ended) continue;
    const auto plan = received.plans.find(demonstration.name);
    if (plan == received.plans.end()) {
      ++tally.plans_missing;
    } else if (!plan->second.second) {
      ++tally.plans_differing;
    }
    static const std::map<GraphKey, GraphArrival> kNone;
    const auto found = received.graphs.find(demonstration.name);
    const auto& arrivals = found == received.graphs.end() ? kNone : found->second;
    tally.graphs_expected += expected.size();
    for (const auto& [key, arrival] : arrivals) {
      ++tally.graphs_received;
      if (!expected.contains(key)) ++tally.graphs_unexpected;
    }
    for (const auto& [key, graph] : expected) {
      const auto arrival = arrivals.find(key);
      if (arrival == arrivals.end()) {
        ++tally.graphs_missing;
        continue;
      }
      if (!arrival->second.last_matches) ++tally.graphs_differing;
      // The frame whose arrival let the service finalize this graph: lag frames later, or the end.
      const auto releasing =
          static_cast<std::size_t>(std::min<std::uint64_t>(key.first + lag, demonstration.sent_s.size() - 1));
      const double beyond_lag = arrival->second.first_s - demonstration.sent_s[releasing];
      const double latency = arrival->second.first_s - demonstration.sent_s[static_cast<std::size_t>(key.first)];
      tally.all_beyond_lag_s.push_back(beyond_lag);
      tally.all_latency_s.push_back(latency);
      for (LatencyWindow* window : {&first, &last}) {
        if (window->holds(demonstration.sent_s[releasing])) {
          window->latency_beyond_lag_s.push_back(beyond_lag);
          window->latency_s.push_back(latency);
        }
      }
    }
    for (const auto& [key, arrival] : arrivals) {
      for (LatencyWindow* window : {&first, &last}) window->graphs_arrived += window->holds(arrival.first_s) ? 1 : 0;
    }
  }
  tally.demonstrations_ended =
      static_cast<std::size_t>(std::count_if(sent.begin(), sent.end(), [](const auto& d) { return d.ended; }));
  const double middle_first_s = 0.5 * (first.begin_s + first.end_s);
  const double middle_last_s = 0.5 * (last.begin_s + last.end_s);
  tally.ended_between = static_cast<double>(std::count_if(sent.begin(), sent.end(), [&](const SentDemonstration& d) {
    return d.ended && d.sent_s.back() >= middle_first_s && d.sent_s.back() < middle_last_s;
  }));
  return tally;
}

SoakVerdict judge_soak(const SoakTally& tally, const LatencyWindow& first, const LatencyWindow& last, double window_s,
                       double rate_hz) {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  SoakVerdict verdict;
  verdict.first_median_s = percentile(first.latency_beyond_lag_s, 50).value_or(kNone);
  verdict.last_median_s = percentile(last.latency_beyond_lag_s, 50).value_or(kNone);
  verdict.behind_bound_s = SoakVerdict::kBehindRatio * std::max(verdict.first_median_s, 1.0 / rate_hz);
  verdict.lost = tally.graphs_missing > 0 || tally.plans_missing > 0;
  verdict.wrong = tally.graphs_differing > 0 || tally.plans_differing > 0;
  verdict.behind = !(verdict.last_median_s <= verdict.behind_bound_s);  // a NaN (no graph measured) fails too
  verdict.rss_ratio = last.rss_mean() / first.rss_mean();
  verdict.flat = verdict.rss_ratio <= SoakVerdict::kFlatRssRatio;
  verdict.judged = window_s >= SoakVerdict::kJudgedWindowS;
  return verdict;
}

}  // namespace showme::bench
