// Real time for the simulation: how many of the 1 kHz ticks are due on a steady clock, and which
// ticks a topic published at a lower rate falls on. The service steps every due tick at once when
// it wakes late, so simulated time keeps to wall time; the clock itself never reads the time.
#pragma once

#include <chrono>
#include <cstdint>

namespace showme::controller {

class TickClock {
 public:
  using Clock = std::chrono::steady_clock;

  // Simulated time 0 is `start`; tick k (k >= 1) is due at start + k * period. Throws
  // InvalidInputError for a period that is not positive.
  explicit TickClock(Clock::time_point start, Clock::duration period = std::chrono::milliseconds(1));

  // The ticks due at `now` not handed out before (0 when `now` is before the next one). More than
  // one means the caller woke late: counted as an overrun, the extra ticks as late ones.
  [[nodiscard]] std::uint64_t take_due(Clock::time_point now);
  // When the next tick is due: what the caller sleeps until.
  [[nodiscard]] Clock::time_point next_due() const;

  [[nodiscard]] std::uint64_t ticks() const { return ticks_; }
  // take_due calls that handed out more than one tick, and the ticks they handed out late.
  [[nodiscard]] std::uint64_t overruns() const { return overruns_; }
  [[nodiscard]] std::uint64_t late_ticks() const { return late_ticks_; }

 private:
  Clock::time_point start_;
  Clock::duration period_;
  std::uint64_t ticks_{0};
  std::uint64_t overruns_{0};
  std::uint64_t late_ticks_{0};
};

// A topic published at `rate_hz` from a loop stepped in ticks of `period_s`: publication k is due
// at the first tick whose time reaches k / rate_hz. A caller that skipped several publications
// (a late loop, or ticks stepped many at a time) gets one, not a burst.
class PublishRate {
 public:
  // Throws InvalidInputError unless 0 < rate_hz and period_s > 0 are finite.
  explicit PublishRate(double rate_hz, double period_s = 0.001);

  // True when a publication is due at `tick` (the first call, at any tick, always is).
  [[nodiscard]] bool due(std::uint64_t tick);

 private:
  double ticks_per_publication_;
  double next_{0.0};  // in ticks
};

}  // namespace showme::controller
