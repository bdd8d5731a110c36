// The load sender of `showme bench soak`: one demonstration's frames played as several concurrent
// demonstrations at camera rate, each under a name of its own, with a record of when every frame
// went out. The frames go to the caller's sink (one DDS writer per slot in the bench), so the
// schedule is tested without DDS.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <stop_token>
#include <string>
#include <vector>

#include "showme/core/element_poses.hpp"

namespace showme::bench {

// One demonstration as the player played it: when each of its frames went out (seconds since
// the start; the end of stream last).
struct SentDemonstration {
  std::string name;
  int slot{0};  // from 1
  std::vector<double> sent_s;
  bool ended{false};
};

struct PlayerOptions {
  int slots{8};
  double rate_hz{30.0};
  double minutes{10.0};         // how long new demonstrations are started
  std::string prefix{"soak_"};  // the demonstrations are named prefix1, prefix2, ...
};

// Plays `frames` (a demonstration's, its end of stream last) as concurrent demonstrations: slot i
// starts i/N of a pass after slot 0, each slot sends one frame per tick; after its end of stream
// a slot starts the next demonstration under a new name until `minutes` have passed, and the
// demonstrations running then are played to their end, so that every one sent can be finished.
//
// sent(), frames_sent() and ended() may be called from other threads while run() runs;
// max_late_s() and late_ticks() once it has returned.
class DemonstrationPlayer {
 public:
  using Clock = std::chrono::steady_clock;
  // Sends one frame of the demonstration that `slot` (from 0) plays, its name set.
  using Send = std::function<void(std::size_t slot, const FramePoses& frame)>;
  // Called after a slot sent its demonstration's end of stream.
  using Ended = std::function<void(std::size_t slot, const FramePoses& end)>;

  DemonstrationPlayer(PlayerOptions options, const std::vector<FramePoses>& frames, Send send, Ended ended);

  // Plays until every slot is done or `stop` is requested; frame times are seconds since `start`.
  void run(const std::stop_token& stop, Clock::time_point start);

  [[nodiscard]] std::vector<SentDemonstration> sent() const;
  [[nodiscard]] std::uint64_t frames_sent() const noexcept { return frames_sent_.load(); }
  [[nodiscard]] std::uint64_t ended() const noexcept { return ended_.load(); }
  [[nodiscard]] double max_late_s() const noexcept { return max_late_s_; }
  [[nodiscard]] std::uint64_t late_ticks() const noexcept { return late_ticks_; }

 private:
  PlayerOptions options_;
  const std::vector<FramePoses>& frames_;
  Send send_;
  Ended on_end_;
  mutable std::mutex mutex_;
  std::vector<SentDemonstration> sent_;
  std::atomic<std::uint64_t> frames_sent_{0};
  std::atomic<std::uint64_t> ended_{0};
  double max_late_s_{0.0};
  std::uint64_t late_ticks_{0};
};

}  // namespace showme::bench
