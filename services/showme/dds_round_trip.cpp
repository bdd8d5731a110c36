#include "dds_round_trip.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <mutex>
#include <regex>
#include <thread>

#include "showme/bench/percentile.hpp"
#include "showme/bench/service_process.hpp"
#include "showme/core/command_runner.hpp"
#include "showme/core/error.hpp"
#include "showme/core/shutdown_signal.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/ping.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/subscription.hpp"
#include "showme/dds/writer.hpp"

namespace showme::cli {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::string_view kPingTopic = "showme/v2/bench/ping";
constexpr std::string_view kPongTopic = "showme/v2/bench/pong";
constexpr std::chrono::seconds kStartTimeout{20};
constexpr std::chrono::seconds kReplyTimeout{5};
constexpr std::chrono::seconds kWarmup{1};
constexpr std::size_t kFixedBytes = 12;  // key, counter, sequence length

double median_of(const std::vector<RoundTripWindow>& windows, double RoundTripWindow::*field) {
  std::vector<double> values;
  values.reserve(windows.size());
  for (const auto& window : windows) values.push_back(window.*field);
  return bench::percentile(std::move(values), 50.0).value_or(0.0);
}

RoundTripWindow window_of(std::vector<double> round_trips_us) {
  RoundTripWindow window;
  window.round_trips = round_trips_us.size();
  window.median_us = bench::percentile(round_trips_us, 50.0).value_or(0.0);
  window.p90_us = bench::percentile(round_trips_us, 90.0).value_or(0.0);
  window.p95_us = bench::percentile(round_trips_us, 95.0).value_or(0.0);
  window.p99_us = bench::percentile(std::move(round_trips_us), 99.0).value_or(0.0);
  return window;
}

double microseconds(Clock::duration duration) { return std::chrono::duration<double, std::micro>(duration).count(); }

double parse_double(const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size())
    throw Error(fmt::format("ddsperf printed '{}' where a number belongs", text));
  return value;
}

}  // namespace

RoundTripFigures summarize(std::vector<RoundTripWindow> windows) {
  RoundTripFigures figures;
  for (const auto& window : windows) figures.round_trips += window.round_trips;
  figures.median_us = median_of(windows, &RoundTripWindow::median_us);
  figures.p90_us = median_of(windows, &RoundTripWindow::p90_us);
  figures.p95_us = median_of(windows, &RoundTripWindow::p95_us);
  figures.p99_us = median_of(windows, &RoundTripWindow::p99_us);
  figures.windows = std::move(windows);
  return figures;
}

std::string_view to_string(Trigger trigger) { return trigger == Trigger::kListener ? "listener" : "waitset"; }

Trigger trigger_of(std::string_view name) {
  for (const auto trigger : {Trigger::kListener, Trigger::kWaitset}) {
    if (to_string(trigger) == name) return trigger;
  }
  throw InvalidInputError(fmt::format("'{}' is no trigger: listener or waitset", name));
}

namespace {

// The ping side of ddsperf's listener mode: the callback of the replies times each one and writes
// the next ping at once, on the thread that received the reply. The bench's thread only sends the
// first ping and collects the windows.
class ListenerPinger {
 public:
  ListenerPinger(const dds::Participant& participant, const dds::Topic<dds::Ping>& ping_topic,
                 const dds::Topic<dds::Ping>& pong_topic)
      : pings_(participant, ping_topic),
        pongs_(participant, pong_topic, [this](dds::Ping&& reply) { on_reply(std::move(reply)); }) {}

  [[nodiscard]] bool wait_for_match(std::chrono::milliseconds timeout) const {
    return pings_.wait_for_readers(1, timeout) && pongs_.wait_for_writers(1, timeout);
  }

  void start(dds::Ping first) {
    const std::scoped_lock lock(mutex_);
    counter_ = first.counter;
    sent_ = Clock::now();
    pings_.write(first);
  }

  // The round trips timed since the last call, once `until` has passed. Throws TimeoutError when
  // no reply came for 5 s, or what a callback threw.
  [[nodiscard]] std::vector<double> take_window(Clock::time_point until) {
    auto last_progress = Clock::now();
    auto answered = answered_.load();
    for (auto now = Clock::now(); now < until; now = Clock::now()) {
      std::this_thread::sleep_for(std::min<Clock::duration>(until - now, std::chrono::milliseconds(100)));
      pongs_.rethrow_callback_error();
      if (answered_.load() != answered) {
        answered = answered_.load();
        last_progress = Clock::now();
      } else if (Clock::now() - last_progress > kReplyTimeout) {
        throw TimeoutError(
            fmt::format("bench dds: no reply to ping {} within {} s", answered + 1, kReplyTimeout.count()));
      }
    }
    const std::scoped_lock lock(mutex_);
    return std::exchange(round_trips_us_, {});
  }

  // The callbacks write no more pings; the subscription, the last member, goes first.
  void stop() {
    const std::scoped_lock lock(mutex_);
    stopped_ = true;
  }

 private:
  void on_reply(dds::Ping&& reply) {
    const auto received = Clock::now();
    const std::scoped_lock lock(mutex_);
    if (stopped_ || reply.counter != counter_) return;
    round_trips_us_.push_back(microseconds(received - sent_));
    ++answered_;
    // As ddsperf, the reply itself is the next ping: same payload, the next counter.
    reply.counter = ++counter_;
    sent_ = Clock::now();
    pings_.write(reply);
  }

  std::mutex mutex_;
  std::uint32_t counter_{0};
  Clock::time_point sent_;
  std::vector<double> round_trips_us_;
  bool stopped_{false};
  std::atomic<std::uint64_t> answered_{0};
  dds::Writer<dds::Ping> pings_;
  dds::Subscription<dds::Ping> pongs_;  // last: its callback uses everything above
};

// The ping side of the waitset mode: write, wait on the reader's waitset, take.
class WaitsetPinger {
 public:
  WaitsetPinger(const dds::Participant& participant, const dds::Topic<dds::Ping>& ping_topic,
                const dds::Topic<dds::Ping>& pong_topic)
      : pings_(participant, ping_topic), pongs_(participant, pong_topic) {}

  [[nodiscard]] bool wait_for_match(std::chrono::milliseconds timeout) const {
    return pings_.wait_for_readers(1, timeout) && pongs_.wait_for_writers(1, timeout);
  }

  void start(dds::Ping first) { ping_ = std::move(first); }

  [[nodiscard]] std::vector<double> take_window(Clock::time_point until) {
    std::vector<double> round_trips_us;
    while (Clock::now() < until) round_trips_us.push_back(round_trip());
    return round_trips_us;
  }

  void stop() {}

 private:
  double round_trip() {
    ++ping_.counter;
    const auto start = Clock::now();
    pings_.write(ping_);
    const auto deadline = start + kReplyTimeout;
    // Wait, then take, as ddsperf's waitset mode does: no take is spent before the reply is there.
    for (;;) {
      const auto now = Clock::now();
      if (now >= deadline || !pongs_.wait_for_data(deadline - now)) {
        throw TimeoutError(
            fmt::format("bench dds: no reply to ping {} within {} s", ping_.counter, kReplyTimeout.count()));
      }
      bool answered = false;
      for (const auto& reply : pongs_.take()) answered = answered || reply.counter == ping_.counter;
      if (answered) return microseconds(Clock::now() - start);
    }
  }

  dds::Ping ping_;
  dds::Writer<dds::Ping> pings_;
  dds::Reader<dds::Ping> pongs_;
};

template <class Pinger>
std::vector<RoundTripWindow> round_trips_with(const std::string& showme_binary, const RoundTripSettings& settings) {
  const auto domain = static_cast<dds_domainid_t>(settings.domain_id);
  dds::Participant participant(domain);
  Pinger pinger(participant, dds::Topic<dds::Ping>{kPingTopic, settings.profile},
                dds::Topic<dds::Ping>{kPongTopic, settings.profile});

  bench::ServiceProcess pong(showme_binary, {"bench", "dds", "--pong", "--domain", std::to_string(settings.domain_id),
                                             "--profile", std::string(dds::to_string(settings.profile)), "--triggers",
                                             std::string(to_string(settings.trigger))});
  if (!pong.wait_for_line_starting("pong: ready", kStartTimeout)) {
    throw Error(fmt::format("showme bench dds --pong did not start within {} s (exit status {}): {}",
                            kStartTimeout.count(), pong.exit_status().value_or(-1), pong.last_lines()));
  }
  if (!pinger.wait_for_match(kStartTimeout)) {
    throw TimeoutError(
        fmt::format("bench dds: the pong process's endpoints did not match within {} s", kStartTimeout.count()));
  }

  dds::Ping first;
  first.counter = 1;
  first.payload.assign(settings.size_bytes > kFixedBytes ? settings.size_bytes - kFixedBytes : 0, std::uint8_t{0xee});
  pinger.start(std::move(first));
  (void)pinger.take_window(Clock::now() + kWarmup);
  std::vector<RoundTripWindow> windows;
  const auto start = Clock::now();
  for (std::int64_t second = 1; second <= settings.duration.count(); ++second)
    windows.push_back(window_of(pinger.take_window(start + std::chrono::seconds(second))));
  pinger.stop();
  return windows;
}

}  // namespace

std::vector<RoundTripWindow> typed_layer_round_trips(const std::string& showme_binary,
                                                     const RoundTripSettings& settings) {
  return settings.trigger == Trigger::kListener ? round_trips_with<ListenerPinger>(showme_binary, settings)
                                                : round_trips_with<WaitsetPinger>(showme_binary, settings);
}

int serve_typed_layer_pongs(int domain_id, dds::QosProfile profile, Trigger trigger) {
  const ShutdownSignal shutdown;
  dds::Participant participant(static_cast<dds_domainid_t>(domain_id));
  const dds::Topic<dds::Ping> ping_topic{kPingTopic, profile};
  dds::Writer<dds::Ping> pongs(participant, dds::Topic<dds::Ping>{kPongTopic, profile});
  if (trigger == Trigger::kListener) {
    // Declared after the writer its callback uses.
    dds::Subscription<dds::Ping> pings(participant, ping_topic, [&pongs](dds::Ping&& ping) { pongs.write(ping); });
    fmt::print("pong: ready on domain {}\n", domain_id);
    std::fflush(stdout);
    while (!shutdown.requested()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      pings.rethrow_callback_error();
    }
    return EXIT_SUCCESS;
  }
  dds::Reader<dds::Ping> pings(participant, ping_topic);
  fmt::print("pong: ready on domain {}\n", domain_id);
  std::fflush(stdout);
  while (!shutdown.requested()) {
    if (!pings.wait_for_data(std::chrono::milliseconds(100))) continue;
    for (const auto& ping : pings.take()) pongs.write(ping);
  }
  return EXIT_SUCCESS;
}

std::vector<RoundTripWindow> ddsperf_round_trips(const std::string& ddsperf, const RoundTripSettings& settings) {
  const std::string domain = std::to_string(settings.domain_id);
  const std::string mode(to_string(settings.trigger));
  bench::ServiceProcess pong(ddsperf, {"-i", domain, "-T", "KS", "pong", mode});
  if (!pong.wait_for_line_starting(fmt::format("[{}] participant", pong.pid()), kStartTimeout)) {
    throw Error(fmt::format("{} pong did not start within {} s (exit status {}): {}", ddsperf, kStartTimeout.count(),
                            pong.exit_status().value_or(-1), pong.last_lines()));
  }
  // minmatch and initwait: ping only once the pong is there. ddsperf pings from its first second
  // on and prints a line per second: the first, left out, is the warm-up, and -D counts both.
  const auto seconds = settings.duration + std::chrono::seconds(1) + kWarmup;
  const CommandResult ping = run_command(
      ddsperf,
      {"-i", domain, "-T", "KS", "-Q", "minmatch:1", "-Q", fmt::format("initwait:{}", kStartTimeout.count()), "-D",
       std::to_string(seconds.count()), "ping", "size", std::to_string(settings.size_bytes), mode},
      seconds + kStartTimeout + kReplyTimeout);
  if (ping.exit_status != 0) {
    throw Error(fmt::format("{} ping exited with status {}: {}{}", ddsperf, ping.exit_status,
                            ping.standard_output.substr(0, 600), ping.standard_error.substr(0, 400)));
  }
  auto windows = parse_ddsperf_ping_output(ping.standard_output);
  if (windows.empty())
    throw Error(fmt::format("{} ping printed no round trips: {}", ddsperf, ping.standard_output.substr(0, 600)));
  return windows;
}

std::vector<RoundTripWindow> parse_ddsperf_ping_output(std::string_view output) {
  static const std::regex kLine(
      R"( size \d+ mean [0-9.]+us min [0-9.]+us 50% ([0-9.]+)us 90% ([0-9.]+)us 99% ([0-9.]+)us max [0-9.]+us cnt (\d+))");
  std::vector<RoundTripWindow> windows;
  const std::string text(output);
  for (auto match = std::sregex_iterator(text.begin(), text.end(), kLine); match != std::sregex_iterator(); ++match) {
    RoundTripWindow window;
    window.median_us = 2.0 * parse_double((*match)[1].str());
    window.p90_us = 2.0 * parse_double((*match)[2].str());
    window.p99_us = 2.0 * parse_double((*match)[3].str());
    window.round_trips = static_cast<std::size_t>(parse_double((*match)[4].str()));
    windows.push_back(window);
  }
  if (windows.size() > 1) windows.erase(windows.begin());
  return windows;
}

}  // namespace showme::cli
