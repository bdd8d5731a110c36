// The round trip of `showme bench dds`: a Ping written by one process, read by another and written
// back, read again by the first, timed from before the write to after the reply is taken. The
// typed layer (Writer<Ping>, and Reader<Ping> or Subscription<Ping>) and Cyclone's ddsperf (ping
// and pong modes, topic KS) are measured the same way: two processes on one domain, both sides
// woken the same way, statistics per one-second window, as ddsperf prints them, and the median of
// those windows.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "showme/dds/qos.hpp"

namespace showme::cli {

// The latency of the round trips of one second, in microseconds.
struct RoundTripWindow {
  std::size_t round_trips{0};
  double median_us{0.0};
  double p90_us{0.0};
  double p95_us{0.0};  // ddsperf prints none: 0 in its windows
  double p99_us{0.0};
};

// The windows of one side at one size, and their medians (a window's statistic, the median over
// windows): one slow second, another program's build beside the bench, moves them little.
struct RoundTripFigures {
  std::vector<RoundTripWindow> windows;
  std::size_t round_trips{0};
  double median_us{0.0};
  double p90_us{0.0};
  double p95_us{0.0};
  double p99_us{0.0};
};
[[nodiscard]] RoundTripFigures summarize(std::vector<RoundTripWindow> windows);

// How each side learns that a sample arrived. kListener is ddsperf's default: the reply is taken
// and answered in the data-available listener, on the thread that received it (the typed layer's
// Subscription); with kWaitset an application thread waits on a waitset, takes and answers (the
// typed layer's Reader).
enum class Trigger { kListener, kWaitset };
[[nodiscard]] std::string_view to_string(Trigger trigger);
// Throws InvalidInputError for a name that is neither "listener" nor "waitset".
[[nodiscard]] Trigger trigger_of(std::string_view name);

struct RoundTripSettings {
  int domain_id{0};
  std::size_t size_bytes{12};        // the serialized sample: 12 bytes of key, counter and length, then the payload
  std::chrono::seconds duration{5};  // measured, after a second of warm-up
  // kLatched is ddsperf's ping/pong QoS but for durability: reliable, keep last 1. A keep-all
  // profile (kStream, kCommand) is held back by unacknowledged samples at this rate.
  dds::QosProfile profile{dds::QosProfile::kLatched};
  Trigger trigger{Trigger::kListener};
};

// The typed layer's round trips: starts `showme bench dds --pong` as a child process (the binary
// `showme_binary`), pings it for a second of warm-up and then for `duration`. With kListener, as
// ddsperf's ping, the reply's callback times it and writes the next ping at once; with kWaitset a
// thread writes, waits and takes. Throws Error when the child fails to start or to match,
// TimeoutError when a reply does not come within 5 s.
[[nodiscard]] std::vector<RoundTripWindow> typed_layer_round_trips(const std::string& showme_binary,
                                                                   const RoundTripSettings& settings);

// The other side of typed_layer_round_trips, run by `showme bench dds --pong`: writes back every
// Ping it receives until SIGINT or SIGTERM, from the Subscription's callback (kListener) or from
// a thread waiting on a Reader (kWaitset). Prints "pong: ready" once its endpoints exist.
int serve_typed_layer_pongs(int domain_id, dds::QosProfile profile, Trigger trigger);

// ddsperf's round trips: `ddsperf pong` as a child process and `ddsperf ping` run for
// `duration` plus its warm-up second, both with the settings' trigger (ddsperf's `listener` or
// `waitset` argument). Throws Error when ddsperf fails.
[[nodiscard]] std::vector<RoundTripWindow> ddsperf_round_trips(const std::string& ddsperf,
                                                               const RoundTripSettings& settings);

// The windows of ddsperf ping's output: its per-second lines "... size S mean M min A 50% B 90% C
// 99% D max E cnt N", whose latencies are half the round trip (ddsperf divides by two), doubled
// back here. The first window (discovery, first pings) is left out when there are more.
[[nodiscard]] std::vector<RoundTripWindow> parse_ddsperf_ping_output(std::string_view output);

}  // namespace showme::cli
