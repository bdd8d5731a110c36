#include "showme/bench/demonstration_player.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <thread>
#include <utility>

namespace showme::bench {

DemonstrationPlayer::DemonstrationPlayer(PlayerOptions options, const std::vector<FramePoses>& frames, Send send,
                                         Ended ended)
    : options_(std::move(options)), frames_(frames), send_(std::move(send)), on_end_(std::move(ended)) {}

void DemonstrationPlayer::run(const std::stop_token& stop, Clock::time_point start) {
  const auto slots = static_cast<std::size_t>(options_.slots);
  const auto pass = static_cast<std::int64_t>(frames_.size());
  const auto last_start_tick = static_cast<std::int64_t>(std::llround(options_.minutes * 60.0 * options_.rate_hz));
  std::vector<std::optional<std::size_t>> playing(slots);  // index into sent_, per slot
  std::vector<std::size_t> position(slots, 0);
  std::vector<bool> done(slots, false);
  for (std::int64_t tick = 0; !stop.stop_requested(); ++tick) {
    const auto due = start + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(static_cast<double>(tick) / options_.rate_hz));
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
        sent_.push_back(
            {fmt::format("{}{}", options_.prefix, sent_.size() + 1), static_cast<int>(slot) + 1, {}, false});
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
      const double sent_at = std::chrono::duration<double>(Clock::now() - start).count();
      send_(slot, frame);
      frames_sent_.fetch_add(1);
      std::lock_guard lock(mutex_);
      SentDemonstration& demonstration = sent_[*playing[slot]];
      demonstration.sent_s.push_back(sent_at);
      if (++position[slot] == frames_.size()) {
        on_end_(slot, frame);
        demonstration.ended = true;
        playing[slot].reset();
        ended_.fetch_add(1);
      }
    }
    if (std::all_of(done.begin(), done.end(), [](bool d) { return d; })) break;
  }
}

std::vector<SentDemonstration> DemonstrationPlayer::sent() const {
  std::lock_guard lock(mutex_);
  return sent_;
}

}  // namespace showme::bench
