// What `showme bench soak` concludes from a run: the scene graphs and plans that arrived for each
// demonstration sent, counted against the offline analysis (lost, differing, unexpected), their
// latencies, the two baseline windows filled, and the verdicts on them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "showme/bench/demonstration_player.hpp"
#include "showme/bench/latency_window.hpp"
#include "showme/core/scene_graph.hpp"

namespace showme::bench {

using GraphKey = std::pair<std::uint64_t, std::string>;  // frame, hand

struct GraphArrival {
  double first_s{0.0};
  bool last_matches{false};  // the latest graph of the frame equals the offline one
  std::size_t copies{0};
};

// Everything the soak received, by demonstration.
struct SoakReceived {
  std::map<std::string, std::map<GraphKey, GraphArrival>> graphs;
  std::map<std::string, std::pair<double, bool>> plans;  // arrival, equal to the offline plan
  std::size_t foreign{0};                                // samples of demonstrations this soak did not send
};

struct SoakTally {
  std::size_t graphs_expected{0};
  std::size_t graphs_received{0};
  std::size_t graphs_unexpected{0};  // received, but not in the offline analysis
  std::size_t graphs_missing{0};
  std::size_t graphs_differing{0};  // whose last copy differs from the offline graph
  std::size_t plans_missing{0};
  std::size_t plans_differing{0};
  std::size_t frames_sent{0};
  std::size_t demonstrations_ended{0};
  // Growth per demonstration finished between the middles of the two windows, and their count.
  double ended_between{0.0};
  std::vector<double> all_beyond_lag_s;  // every graph's, the whole run
  std::vector<double> all_latency_s;
};

// Counts what arrived for every demonstration played to its end against `expected` (the offline
// graphs of one demonstration), and fills the windows `first` and `last` (their bounds set) with
// the frames sent, the first arrivals and the latencies of the graphs released in them. A graph's
// latency beyond the lag runs from the send of the frame that let the service finalize it: `lag`
// frames after its own, or the end of stream.
[[nodiscard]] SoakTally tally_soak(const std::vector<SentDemonstration>& sent, const SoakReceived& received,
                                   const std::map<GraphKey, SceneGraph>& expected, std::uint64_t lag,
                                   LatencyWindow& first, LatencyWindow& last);

// The verdicts on a soak. Falling behind and memory are judged only on windows of a full
// kJudgedWindowS: windows of a few seconds show no trend (the service's first allocations weigh
// more than any growth).
struct SoakVerdict {
  static constexpr double kJudgedWindowS = 60.0;
  // Fell behind: the last window's median latency beyond the lag over this many times the first
  // window's (or over this many frame periods, if the first window's median is shorter than one).
  static constexpr double kBehindRatio = 3.0;
  // Memory counts as flat while the last window's mean RSS stays within this factor of the first's.
  static constexpr double kFlatRssRatio = 1.25;

  double first_median_s{0.0};
  double last_median_s{0.0};
  double behind_bound_s{0.0};
  double rss_ratio{0.0};
  bool lost{false};
  bool wrong{false};
  bool behind{false};  // also when no graph was measured in the last window
  bool flat{false};
  bool judged{false};

  [[nodiscard]] bool failed() const { return lost || wrong || (judged && (behind || !flat)); }
};

// `window_s` is the windows' length, `rate_hz` the frame rate.
[[nodiscard]] SoakVerdict judge_soak(const SoakTally& tally, const LatencyWindow& first, const LatencyWindow& last,
                                     double window_s, double rate_hz);

}  // namespace showme::bench
