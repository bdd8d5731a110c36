// `showme bench soak`: the real showme-analysis service fed several concurrent demonstrations at
// camera rate for minutes, over DDS as perception would feed it. Every scene graph and plan it
// publishes is checked against the offline analysis of the same stream (a sample lost shows as
// one missing), and the run's own first minute is the baseline of its last: latency, throughput
// and the service's resident memory, so that a backlog or a leak shows as a ratio.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "service_process.hpp"
#include "showme/analysis/analysis_parameters.hpp"
#include "showme/analysis/demonstration_analysis.hpp"
#include "showme/analysis/streaming_analysis.hpp"
#include "showme/bench/percentile.hpp"
#include "showme/core/element_poses.hpp"
#include "showme/core/error.hpp"
#include "showme/core/pose_stream.hpp"
#include "showme/core/scene_description.hpp"
#include "showme/core/scene_graph.hpp"
#include "showme/core/text_file.hpp"
#include "showme/dds/domain_option.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/topic_names.hpp"
#include "showme/dds/writer.hpp"

namespace showme::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr std::chrono::seconds kStartTimeout{60};
constexpr double kRssIntervalS = 2.0;
// The baseline windows: a minute each, shorter in a short run (a quarter of it).
constexpr double kWindowS = 60.0;
// After the last end of stream, the service's last graphs and plans must come within this.
constexpr std::chrono::seconds kTailTimeout{60};
// Fell behind: the last window's median latency beyond the lag over this many times the first
// window's (or over this many frame periods, if the first window's median is shorter than one).
constexpr double kBehindRatio = 3.0;
// Memory counts as flat while the last window's mean RSS stays within this factor of the first's.
constexpr double kFlatRssRatio = 1.25;
// Windows of a few seconds show no trend (the service's first allocations weigh more than any
// growth): falling behind and memory are judged only on windows of a full kWindowS.

struct SoakOptions {
  int demonstrations{8};
  double rate_hz{30.0};
  double minutes{10.0};
  int domain_id{230};
  std::string demonstration{"examples/cups_on_tray"};
  std::string json;
};

// The bundled stream as the service receives it: one sample per frame from 0 (frames without a
// detection included), then the end of stream. The demonstration's name is set when it is sent.
std::vector<FramePoses> frames_of(const PoseStream& poses, double rate_hz) {
  std::vector<FramePoses> frames(static_cast<std::size_t>(poses.frame_count()));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    frames[i].frame = i;
    frames[i].time_s = static_cast<double>(i) / rate_hz;
  }
  for (const auto& sample : poses.samples) {
    auto& frame = frames[static_cast<std::size_t>(sample.frame)];
    frame.time_s = sample.time_s;
    frame.elements.push_back({sample.element, sample.pose});
  }
  FramePoses end;
  end.frame = frames.size();
  end.time_s = static_cast<double>(frames.size()) / rate_hz;
  end.end_of_stream = true;
  frames.push_back(end);
  return frames;
}

using GraphKey = std::pair<std::uint64_t, std::string>;  // frame, hand

// One demonstration as the sender played it: when each of its frames went out (seconds since
// the start of the soak; the end of stream last).
struct SentDemonstration {
  std::string name;
  int slot{0};
  std::vector<double> sent_s;
  bool ended{false};
};

struct GraphArrival {
  double first_s{0.0};
  bool last_matches{false};  // the latest graph of the frame equals the offline one
  std::size_t copies{0};
};

struct Received {
  std::map<std::string, std::map<GraphKey, GraphArrival>> graphs;  // by demonstration
  std::map<std::string, std::pair<double, bool>> plans;            // arrival, equal to the offline plan
  std::size_t foreign{0};  // samples of demonstrations this soak did not send
};

struct ProcessSample {
  double t_s;
  double rss_bytes;
  double cpu_s;  // CPU time the service used so far
};

// Plays `frames` as concurrent demonstrations: slot i starts i/N of a pass after slot 0, each
// slot sends one frame per tick; after its end of stream a slot starts the next demonstration
// under a new name until the soak's duration has passed, and the demonstrations running then
// are played to their end, so that every one sent is one the service can finish.
class Sender {
 public:
  Sender(dds::Participant& participant, const SoakOptions& options, const std::vector<FramePoses>& frames)
      : options_(options), frames_(frames) {
    for (int slot = 0; slot < options.demonstrations; ++slot) {
      writers_.push_back(std::make_unique<dds::Writer<FramePoses>>(participant, dds::topics::kElementPoses));
    }
  }

  [[nodiscard]] bool wait_for_readers(std::chrono::milliseconds timeout) const {
    return std::all_of(writers_.begin(), writers_.end(), [&](const auto& writer) { return writer->wait_for_readers(1, timeout); });
  }

  // Frame times are kept as seconds since `start`.
  void run(const std::stop_token& stop, Clock::time_point start) {
    start_ = start;
    const auto slots = static_cast<std::size_t>(options_.demonstrations);
    const auto pass = static_cast<std::int64_t>(frames_.size());
    const auto last_start_tick = static_cast<std::int64_t>(std::llround(options_.minutes * 60.0 * options_.rate_hz));
    std::vector<std::optional<std::size_t>> playing(slots);  // index into sent_, per slot
    std::vector<std::size_t> position(slots, 0);
    std::vector<bool> done(slots, false);
    for (std::int64_t tick = 0; !stop.stop_requested(); ++tick) {
      const auto due = start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(static_cast<double>(tick) / options_.rate_hz));
      std::this_thread::sleep_until(due);
      const double late_s = std::chrono::duration<double>(Clock::now() - due).count();
      max_late_s_ = std::max(max_late_s_, late_s);
      if (late_s > 1.0 / options_.rate_hz) ++late_ticks_;
      for (std::size_t slot = 0; slot < slots; ++slot) {
        if (done[slot]) continue;
        if (!playing[slot]) {
          const std::int64_t first_tick = static_cast<std::int64_t>(slot) * pass / static_cast<std::int64_t>(slots);
          if (tick < first_tick) continue;
          if (tick >= last_start_tick && !sent_.empty()) {
            done[slot] = true;
            continue;
          }
          std::lock_guard lock(mutex_);
          sent_.push_back({fmt::format("soak_{}", sent_.size() + 1), static_cast<int>(slot) + 1, {}, false});
          sent_.back().sent_s.reserve(frames_.size());
          playing[slot] = sent_.size() - 1;
          position[slot] = 0;
        }
        FramePoses frame = frames_[position[slot]];
        std::string name;
        {
          std::lock_guard lock(mutex_);
          name = sent_[*playing[slot]].name;
        }
        frame.demonstration = name;
        const double sent_at = std::chrono::duration<double>(Clock::now() - start_).count();
        writers_[slot]->write(frame);
        frames_sent_.fetch_add(1);
        std::lock_guard lock(mutex_);
        SentDemonstration& demonstration = sent_[*playing[slot]];
        demonstration.sent_s.push_back(sent_at);
        if (++position[slot] == frames_.size()) {
          // The perception service's writer goes away after its end of stream; this one lives on
          // for the next demonstration, so it lets the key go itself.
          writers_[slot]->unregister(frame);
          demonstration.ended = true;
          playing[slot].reset();
          ended_.fetch_add(1);
        }
      }
      if (std::all_of(done.begin(), done.end(), [](bool d) { return d; })) break;
    }
  }

  // Copies of the record, safe while the sender runs.
  [[nodiscard]] std::vector<SentDemonstration> sent() const {
    std::lock_guard lock(mutex_);
    return sent_;
  }
  [[nodiscard]] std::uint64_t frames_sent() const noexcept { return frames_sent_.load(); }
  [[nodiscard]] std::uint64_t ended() const noexcept { return ended_.load(); }
  // Read after the sender's thread has been joined.
  [[nodiscard]] double max_late_s() const noexcept { return max_late_s_; }
  [[nodiscard]] std::uint64_t late_ticks() const noexcept { return late_ticks_; }

 private:
  const SoakOptions& options_;
  const std::vector<FramePoses>& frames_;
  Clock::time_point start_;
  std::vector<std::unique_ptr<dds::Writer<FramePoses>>> writers_;  // one per slot, as one camera each
  mutable std::mutex mutex_;
  std::vector<SentDemonstration> sent_;
  std::atomic<std::uint64_t> frames_sent_{0};
  std::atomic<std::uint64_t> ended_{0};
  double max_late_s_{0.0};
  std::uint64_t late_ticks_{0};
};

template <class T, class Use>
void take_all(dds::Reader<T>& reader, Use use) {
  while (true) {
    auto values = reader.take();
    if (values.empty()) return;
    for (auto& value : values) use(std::move(value));
  }
}

// An empty series prints "nan" and is written as null, as before percentiles were optional.
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

struct Window {
  double begin_s{0.0};
  double end_s{0.0};
  std::vector<double> latency_beyond_lag_s;  // graphs whose releasing frame was sent in the window
  std::vector<double> latency_s;             // the same graphs, from their own frame's send
  std::size_t graphs_arrived{0};             // first arrivals in the window
  std::size_t frames_sent{0};
  std::vector<double> rss_bytes;
  std::vector<ProcessSample> samples;

  [[nodiscard]] bool holds(double t_s) const { return t_s >= begin_s && t_s < end_s; }
  [[nodiscard]] double seconds() const { return end_s - begin_s; }
  [[nodiscard]] double graphs_per_s() const { return static_cast<double>(graphs_arrived) / seconds(); }
  [[nodiscard]] double frames_per_s() const { return static_cast<double>(frames_sent) / seconds(); }
  [[nodiscard]] double rss_mean() const {
    double sum = 0.0;
    for (double bytes : rss_bytes) sum += bytes;
    return rss_bytes.empty() ? std::nan("") : sum / static_cast<double>(rss_bytes.size());
  }
  // The service's CPU time over the window's wall time: 1.0 is one core busy all the time.
  [[nodiscard]] double cpu_share() const {
    if (samples.size() < 2) return std::nan("");
    return (samples.back().cpu_s - samples.front().cpu_s) / (samples.back().t_s - samples.front().t_s);
  }
  [[nodiscard]] nlohmann::json to_json() const {
    const auto number = [](double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(); };
    return {{"begin_s", begin_s},
            {"end_s", end_s},
            {"frames_per_s", frames_per_s()},
            {"graphs_per_s", graphs_per_s()},
            {"graphs_measured", latency_s.size()},
            {"latency_beyond_lag_ms_median", number(1e3 * bench::percentile(latency_beyond_lag_s, 50).value_or(kNone))},
            {"latency_beyond_lag_ms_p95", number(1e3 * bench::percentile(latency_beyond_lag_s, 95).value_or(kNone))},
            {"latency_beyond_lag_ms_max", number(1e3 * bench::percentile(latency_beyond_lag_s, 100).value_or(kNone))},
            {"latency_ms_median", number(1e3 * bench::percentile(latency_s, 50).value_or(kNone))},
            {"latency_ms_p95", number(1e3 * bench::percentile(latency_s, 95).value_or(kNone))},
            {"rss_mb_mean", number(rss_mean() / 1e6)},
            {"cpu_share", number(cpu_share())}};
  }
};

// Least-squares slope of RSS over time, in bytes per second.
double rss_slope(const std::vector<ProcessSample>& samples, double from_s, double to_s) {
  double n = 0, st = 0, sb = 0, stt = 0, stb = 0;
  for (const auto& sample : samples) {
    if (sample.t_s < from_s || sample.t_s > to_s) continue;
    n += 1;
    st += sample.t_s;
    sb += sample.rss_bytes;
    stt += sample.t_s * sample.t_s;
    stb += sample.t_s * sample.rss_bytes;
  }
  const double denominator = n * stt - st * st;
  return n < 2 || denominator <= 0.0 ? std::nan("") : (n * stb - st * sb) / denominator;
}

void validate(const SoakOptions& options) {
  if (options.demonstrations < 1) throw InvalidInputError("bench soak: --demonstrations must be at least 1");
  if (!(options.rate_hz > 0.0) || options.rate_hz > 1000.0) throw InvalidInputError("bench soak: --rate must be in (0, 1000] Hz");
  if (!(options.minutes > 0.0)) throw InvalidInputError("bench soak: --minutes must be positive");
}

int run_bench_soak(const SoakOptions& options) {
  validate(options);
  const std::string uri = use_dds_configuration();
  const fs::path directory(options.demonstration);
  const fs::path scene_path = directory / "scene.yaml";
  const SceneDescription scene = read_scene_description(scene_path);
  const PoseStream poses = read_pose_stream(directory / "poses.csv");
  const std::vector<FramePoses> frames = frames_of(poses, options.rate_hz);
  const analysis::AnalysisParameters parameters;
  // What the service must publish for every demonstration: the offline analysis of the stream.
  const analysis::AnalysisResult offline = analysis::analyze_demonstration(poses, directory.string(), scene, parameters);
  std::map<GraphKey, SceneGraph> expected;
  for (const auto& graph : offline.scene_graphs) expected.emplace(GraphKey{graph.frame, graph.hand}, graph);
  const std::uint64_t lag = analysis::StreamingAnalysis(scene, parameters, "lag").lag_frames();
  const std::string analysis_binary = sibling_executable("showme-analysis");

  const double duration_s = options.minutes * 60.0;
  const double pass_s = static_cast<double>(frames.size()) / options.rate_hz;
  const double window_s = std::min(kWindowS, duration_s / 4.0);
  const double warmup_s = std::min(pass_s, duration_s / 4.0);
  fmt::print("showme bench soak: {} concurrent demonstrations at {:g} Hz for {:g} min into {} on domain {}\n", options.demonstrations,
             options.rate_hz, options.minutes, analysis_binary, options.domain_id);
  fmt::print("  CYCLONEDDS_URI={}; CPU: {} x{}\n", uri, cpu_model_name(), std::thread::hardware_concurrency());
  fmt::print("  each demonstration: {} played once ({} frames + end of stream, {:.1f} s), under a name of its own; offline: {} scene "
             "graphs, {} activities; the service's lag: {} frames ({:.2f} s)\n",
             directory.string(), frames.size() - 1, pass_s, expected.size(), offline.task_plan.activities.size(), lag,
             static_cast<double>(lag) / options.rate_hz);
  std::fflush(stdout);

  const auto domain = dds::domain_of(options.domain_id);
  dds::Participant participant(domain);
  dds::Reader<SceneGraph> graphs(participant, dds::topics::kSceneGraphs);
  dds::Reader<TaskPlan> plans(participant, dds::topics::kTaskPlans);
  Sender sender(participant, options, frames);

  ServiceProcess service(analysis_binary, {"--scene", scene_path.string(), "--domain", std::to_string(options.domain_id)});
  if (!service.wait_for_line_starting("showme-analysis: analysing", kStartTimeout)) {
    throw Error(fmt::format("showme-analysis did not say it was ready within {} s (exit status {}): {}", kStartTimeout.count(),
                            service.exit_status().value_or(-1), service.last_lines()));
  }
  if (!sender.wait_for_readers(kStartTimeout) || !graphs.wait_for_writers(1, kStartTimeout) || !plans.wait_for_writers(1, kStartTimeout)) {
    throw TimeoutError(fmt::format("bench soak: the service's endpoints did not match within {} s", kStartTimeout.count()));
  }
  const double idle_rss = resident_bytes(service.pid()).value_or(std::nan(""));

  const auto start = Clock::now();
  const auto since_start = [start] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  std::exception_ptr send_failure;
  std::atomic<bool> sending{true};
  Received received;
  std::vector<ProcessSample> service_samples;
  {
    // A jthread: on every way out of this block the sender is asked to stop and joined.
    std::jthread sending_thread([&](const std::stop_token& stop) {
      try {
        sender.run(stop, start);
      } catch (...) {
        send_failure = std::current_exception();
      }
      sending = false;
    });
    const double progress_every_s = std::max(5.0, std::min(60.0, duration_s / 10.0));
    double next_rss_s = 0.0;
    double next_progress_s = progress_every_s;
    std::optional<Clock::time_point> tail_deadline;
    const auto complete = [&] {
      const auto sent = sender.sent();
      for (const auto& demonstration : sent) {
        if (!received.plans.contains(demonstration.name)) return false;
        const auto found = received.graphs.find(demonstration.name);
        if ((found == received.graphs.end() ? 0 : found->second.size()) < expected.size()) return false;
      }
      return true;
    };
    while (true) {
      (void)graphs.wait_for_data(std::chrono::milliseconds(20));
      take_all(graphs, [&](const SceneGraph& graph) {
        const double t_s = since_start();
        if (!graph.demonstration.starts_with("soak_")) {
          ++received.foreign;
          return;
        }
        auto& arrival = received.graphs[graph.demonstration][GraphKey{graph.frame, graph.hand}];
        if (arrival.copies++ == 0) arrival.first_s = t_s;
        const auto offline_graph = expected.find(GraphKey{graph.frame, graph.hand});
        arrival.last_matches = offline_graph != expected.end() && same_interaction(graph, offline_graph->second);
      });
      take_all(plans, [&](const TaskPlan& plan) {
        if (!plan.demonstration.starts_with("soak_")) {
          ++received.foreign;
          return;
        }
        received.plans[plan.demonstration] = {since_start(), plan.activities == offline.task_plan.activities};
      });
      const double now_s = since_start();
      if (now_s >= next_rss_s) {
        const auto bytes = resident_bytes(service.pid());
        const auto cpu = cpu_seconds(service.pid());
        if (bytes && cpu) service_samples.push_back({now_s, *bytes, *cpu});
        next_rss_s += kRssIntervalS;
      }
      if (const auto status = service.exit_status()) {
        throw Error(fmt::format("showme-analysis exited with status {} {:.0f} s into the soak: {}", *status, now_s, service.last_lines()));
      }
      if (now_s >= next_progress_s) {
        std::size_t graph_count = 0;
        for (const auto& [name, keys] : received.graphs) graph_count += keys.size();
        fmt::print("  {:6.0f} s: {} frames sent, {} demonstrations ended, {} graphs and {} plans received, analysis RSS {:.1f} MB\n", now_s,
                   sender.frames_sent(), sender.ended(), graph_count, received.plans.size(), service_samples.empty() ? 0.0 : service_samples.back().rss_bytes / 1e6);
        std::fflush(stdout);
        next_progress_s += progress_every_s;
      }
      if (!sending) {
        if (send_failure) std::rethrow_exception(send_failure);
        if (!tail_deadline) tail_deadline = Clock::now() + kTailTimeout;
        if (complete() || Clock::now() >= *tail_deadline) break;
      }
    }
  }
  const double finished_s = since_start();
  const double final_rss = resident_bytes(service.pid()).value_or(std::nan(""));

  // Counts and latencies, against what was sent.
  const auto sent = sender.sent();
  Window first;
  first.begin_s = warmup_s;
  first.end_s = warmup_s + window_s;
  Window last;
  last.begin_s = duration_s - window_s;
  last.end_s = duration_s;
  std::size_t graphs_expected = 0, graphs_missing = 0, graphs_differing = 0, graphs_received = 0, graphs_unexpected = 0;
  std::size_t plans_missing = 0, plans_differing = 0, frames_sent = 0;
  std::vector<double> all_beyond_lag, all_latency;
  for (const auto& demonstration : sent) {
    frames_sent += demonstration.sent_s.size();
    for (const double t_s : demonstration.sent_s) {
      for (Window* window : {&first, &last}) window->frames_sent += window->holds(t_s) ? 1 : 0;
    }
    if (!demonstration.ended) continue;
    const auto plan = received.plans.find(demonstration.name);
    if (plan == received.plans.end()) {
      ++plans_missing;
    } else if (!plan->second.second) {
      ++plans_differing;
    }
    static const std::map<GraphKey, GraphArrival> kNone;
    const auto found = received.graphs.find(demonstration.name);
    const auto& arrivals = found == received.graphs.end() ? kNone : found->second;
    graphs_expected += expected.size();
    for (const auto& [key, arrival] : arrivals) {
      ++graphs_received;
      if (!expected.contains(key)) ++graphs_unexpected;
    }
    for (const auto& [key, graph] : expected) {
      const auto arrival = arrivals.find(key);
      if (arrival == arrivals.end()) {
        ++graphs_missing;
        continue;
      }
      if (!arrival->second.last_matches) ++graphs_differing;
      // The frame whose arrival let the service finalize this graph: lag frames later, or the end.
      const auto releasing = static_cast<std::size_t>(std::min<std::uint64_t>(key.first + lag, demonstration.sent_s.size() - 1));
      const double beyond_lag = arrival->second.first_s - demonstration.sent_s[releasing];
      const double latency = arrival->second.first_s - demonstration.sent_s[static_cast<std::size_t>(key.first)];
      all_beyond_lag.push_back(beyond_lag);
      all_latency.push_back(latency);
      for (Window* window : {&first, &last}) {
        if (window->holds(demonstration.sent_s[releasing])) {
          window->latency_beyond_lag_s.push_back(beyond_lag);
          window->latency_s.push_back(latency);
        }
      }
    }
    for (const auto& [key, arrival] : arrivals) {
      for (Window* window : {&first, &last}) window->graphs_arrived += window->holds(arrival.first_s) ? 1 : 0;
    }
  }
  for (const auto& sample : service_samples) {
    for (Window* window : {&first, &last}) {
      if (!window->holds(sample.t_s)) continue;
      window->rss_bytes.push_back(sample.rss_bytes);
      window->samples.push_back(sample);
    }
  }
  const std::size_t ended = static_cast<std::size_t>(std::count_if(sent.begin(), sent.end(), [](const auto& d) { return d.ended; }));
  const double slope_mb_per_min = rss_slope(service_samples, warmup_s, duration_s) * 60.0 / 1e6;
  // Growth per demonstration finished between the two windows: what state kept per demonstration
  // (latched plans and segmentations, one per name, for late joiners) would cost.
  const double middle_first_s = 0.5 * (first.begin_s + first.end_s), middle_last_s = 0.5 * (last.begin_s + last.end_s);
  const auto ended_between = static_cast<double>(std::count_if(sent.begin(), sent.end(), [&](const SentDemonstration& d) {
    return d.ended && d.sent_s.back() >= middle_first_s && d.sent_s.back() < middle_last_s;
  }));
  const double kb_per_demonstration = ended_between > 0 ? (last.rss_mean() - first.rss_mean()) / ended_between / 1e3 : std::nan("");
  const double first_median = bench::percentile(first.latency_beyond_lag_s, 50).value_or(kNone);
  const double last_median = bench::percentile(last.latency_beyond_lag_s, 50).value_or(kNone);
  const double behind_bound = kBehindRatio * std::max(first_median, 1.0 / options.rate_hz);
  const bool lost = graphs_missing > 0 || plans_missing > 0;
  const bool wrong = graphs_differing > 0 || plans_differing > 0;
  const bool behind = !(last_median <= behind_bound);  // a NaN (no graph measured) fails too
  const double rss_ratio = last.rss_mean() / first.rss_mean();
  const bool flat = rss_ratio <= kFlatRssRatio;
  const bool judged = window_s >= kWindowS;

  const auto ms = [](double s) { return 1e3 * s; };
  const auto ratio = [](double a, double b) { return b > 0.0 ? a / b : std::nan(""); };
  fmt::print("finished after {:.0f} s: {} demonstrations sent ({} ended), {} frames, sender at most {:.1f} ms late ({} ticks over one period)\n",
             finished_s, sent.size(), ended, frames_sent, ms(sender.max_late_s()), sender.late_ticks());
  fmt::print("  scene graphs: {} expected, {} received ({} not in the offline analysis), {} missing, {} whose last copy differs from "
             "the offline graph; {} samples of other demonstrations\n",
             graphs_expected, graphs_received, graphs_unexpected, graphs_missing, graphs_differing, received.foreign);
  fmt::print("  task plans: {} expected, {} received, {} missing, {} differing from the offline plan\n", ended, received.plans.size(),
             plans_missing, plans_differing);
  fmt::print("  latency of a graph from the send of the frame that let the service finalize it (its own + {} frames, or the end "
             "of stream), whole run: median {:.1f} ms, p95 {:.1f} ms, max {:.1f} ms; from its own frame: median {:.0f} ms\n",
             lag, ms(bench::percentile(all_beyond_lag, 50).value_or(kNone)), ms(bench::percentile(all_beyond_lag, 95).value_or(kNone)), ms(bench::percentile(all_beyond_lag, 100).value_or(kNone)),
             ms(bench::percentile(all_latency, 50).value_or(kNone)));
  fmt::print("\n  | measure | first window {:.0f}-{:.0f} s | last window {:.0f}-{:.0f} s | last / first |\n", first.begin_s, first.end_s,
             last.begin_s, last.end_s);
  fmt::print("  | --- | ---: | ---: | ---: |\n");
  fmt::print("  | frames sent /s | {:.1f} | {:.1f} | {:.2f} |\n", first.frames_per_s(), last.frames_per_s(),
             ratio(last.frames_per_s(), first.frames_per_s()));
  fmt::print("  | scene graphs received /s | {:.1f} | {:.1f} | {:.2f} |\n", first.graphs_per_s(), last.graphs_per_s(),
             ratio(last.graphs_per_s(), first.graphs_per_s()));
  for (const auto& [label, p] : {std::pair{"median", 50.0}, std::pair{"p95", 95.0}, std::pair{"max", 100.0}}) {
    const double a = bench::percentile(first.latency_beyond_lag_s, p).value_or(kNone), b = bench::percentile(last.latency_beyond_lag_s, p).value_or(kNone);
    fmt::print("  | latency beyond the lag, {} (ms) | {:.1f} | {:.1f} | {:.2f} |\n", label, ms(a), ms(b), ratio(b, a));
  }
  {
    const double a = bench::percentile(first.latency_s, 50).value_or(kNone), b = bench::percentile(last.latency_s, 50).value_or(kNone);
    fmt::print("  | latency from the graph's own frame, median (ms) | {:.0f} | {:.0f} | {:.2f} |\n", ms(a), ms(b), ratio(b, a));
  }
  fmt::print("  | analysis CPU (share of one core) | {:.3f} | {:.3f} | {:.2f} |\n", first.cpu_share(), last.cpu_share(),
             ratio(last.cpu_share(), first.cpu_share()));
  fmt::print("  | analysis RSS, mean (MB) | {:.1f} | {:.1f} | {:.3f} |\n\n", first.rss_mean() / 1e6, last.rss_mean() / 1e6, rss_ratio);
  fmt::print("  analysis RSS: {:.1f} MB idle before the soak, {:.1f} MB at the end; slope over {:.0f}-{:.0f} s: {:+.2f} MB/min ({} samples); "
             "last - first window: {:+.1f} KB per demonstration finished between them ({:.0f})\n",
             idle_rss / 1e6, final_rss / 1e6, warmup_s, duration_s, slope_mb_per_min, service_samples.size(), kb_per_demonstration,
             ended_between);
  fmt::print("  no sample lost: {}; every graph and plan as offline: {}; kept up (last median {:.1f} ms <= {:.1f} ms): {}; memory flat "
             "(last / first RSS {:.3f} <= {:.2f}): {}{}\n",
             lost ? "NO" : "yes", wrong ? "NO" : "yes", ms(last_median), ms(behind_bound), behind ? "NO" : "yes", rss_ratio, kFlatRssRatio,
             flat ? "yes" : "NO", judged ? "" : fmt::format(" (the last two not judged: windows of {:.0f} s, under {:.0f} s)", window_s, kWindowS));

  if (!options.json.empty()) {
    nlohmann::json rss_json = nlohmann::json::array();
    for (const auto& sample : service_samples) rss_json.push_back({sample.t_s, sample.rss_bytes / 1e6, sample.cpu_s});
    const nlohmann::json report = {{"benchmark", "soak"},
                                   {"demonstrations", options.demonstrations},
                                   {"rate_hz", options.rate_hz},
                                   {"minutes", options.minutes},
                                   {"domain", options.domain_id},
                                   {"cyclonedds_uri", uri},
                                   {"cpu", cpu_model_name()},
                                   {"lag_frames", lag},
                                   {"frames_per_demonstration", frames.size()},
                                   {"demonstrations_sent", sent.size()},
                                   {"demonstrations_ended", ended},
                                   {"frames_sent", frames_sent},
                                   {"sender_max_late_ms", ms(sender.max_late_s())},
                                   {"graphs_expected", graphs_expected},
                                   {"graphs_received", graphs_received},
                                   {"graphs_missing", graphs_missing},
                                   {"graphs_differing", graphs_differing},
                                   {"plans_missing", plans_missing},
                                   {"plans_differing", plans_differing},
                                   {"first_window", first.to_json()},
                                   {"last_window", last.to_json()},
                                   {"rss_idle_mb", idle_rss / 1e6},
                                   {"rss_final_mb", final_rss / 1e6},
                                   {"rss_slope_mb_per_min", std::isfinite(slope_mb_per_min) ? nlohmann::json(slope_mb_per_min) : nlohmann::json()},
                                   {"samples_t_s_rss_mb_cpu_s", rss_json},
                                   {"rss_growth_kb_per_demonstration", std::isfinite(kb_per_demonstration) ? nlohmann::json(kb_per_demonstration) : nlohmann::json()},
                                   {"lost", lost},
                                   {"differing", wrong},
                                   {"fell_behind", behind},
                                   {"memory_flat", flat},
                                   {"baseline_judged", judged}};
    write_text_file(options.json, report.dump(2) + "\n", "bench soak report");
  }
  return lost || wrong || (judged && (behind || !flat)) ? EXIT_FAILURE : EXIT_SUCCESS;
}

}  // namespace

void add_bench_soak_command(CLI::App& bench, Action& action) {
  auto options = std::make_shared<SoakOptions>();
  CLI::App* command = bench.add_subcommand(
      "soak", "The showme-analysis service fed concurrent demonstrations at camera rate: samples lost, latency, throughput and memory, "
              "last minute against first");
  command->add_option("--demonstrations", options->demonstrations, "Demonstrations streamed at once")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  command->add_option("--rate", options->rate_hz, "Frames per second of each demonstration")
      ->check(CLI::Range(0.1, 1000.0))
      ->capture_default_str();
  command->add_option("--minutes", options->minutes, "How long new demonstrations are started (those running then are played to their end)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  dds::add_domain_option(*command, options->domain_id, "A DDS domain of its own");
  command->add_option("--demonstration", options->demonstration, "Directory with poses.csv and scene.yaml, played over and over")
      ->check(CLI::ExistingDirectory)
      ->capture_default_str();
  command->add_option("--json", options->json, "Also write the figures to this JSON file");
  command->callback([&action, options] { action = [options] { return run_bench_soak(*options); }; });
}

}  // namespace showme::cli
