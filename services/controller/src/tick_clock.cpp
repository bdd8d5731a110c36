#include "showme/controller/tick_clock.hpp"

#include <fmt/format.h>

#include <cmath>

#include "showme/core/error.hpp"

namespace showme::controller {

TickClock::TickClock(Clock::time_point start, Clock::duration period) : start_(start), period_(period) {
  if (period_ <= Clock::duration::zero()) throw InvalidInputError("the tick period must be positive");
}

std::uint64_t TickClock::take_due(Clock::time_point now) {
  if (now < start_) return 0;
  const auto elapsed = static_cast<std::uint64_t>((now - start_) / period_);
  if (elapsed <= ticks_) return 0;
  const std::uint64_t due = elapsed - ticks_;
  ticks_ = elapsed;
  if (due > 1) {
    ++overruns_;
    late_ticks_ += due - 1;
  }
  return due;
}

TickClock::Clock::time_point TickClock::next_due() const {
  return start_ + period_ * static_cast<Clock::rep>(ticks_ + 1);
}

PublishRate::PublishRate(double rate_hz, double period_s) {
  if (!std::isfinite(rate_hz) || !std::isfinite(period_s) || rate_hz <= 0.0 || period_s <= 0.0) {
    throw InvalidInputError(
        fmt::format("publication rate {} Hz with tick period {} s: both must be positive", rate_hz, period_s));
  }
  ticks_per_publication_ = 1.0 / (rate_hz * period_s);
}

bool PublishRate::due(std::uint64_t tick) {
  const auto now = static_cast<double>(tick);
  // The tolerance keeps a publication whose time is a whole tick (10 ms at 100 Hz) on that tick
  // although k * (1 / (rate * period)) rounds either way.
  if (now + 1e-9 < next_) return false;
  next_ = (std::floor((now + 1e-9) / ticks_per_publication_) + 1.0) * ticks_per_publication_;
  return true;
}

}  // namespace showme::controller
