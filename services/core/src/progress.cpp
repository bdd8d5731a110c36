#include "showme/core/progress.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace showme {
namespace {

constexpr auto kRedrawInterval = std::chrono::milliseconds(200);

std::string duration_text(double seconds) {
  const auto whole = static_cast<std::int64_t>(std::lround(seconds));
  if (whole < 60) return fmt::format("{} s", whole);
  if (whole < 3600) return fmt::format("{} min {:02} s", whole / 60, whole % 60);
  return fmt::format("{} h {:02} min", whole / 3600, (whole % 3600) / 60);
}

}  // namespace

std::string progress_line(const std::string& label, std::int64_t done, std::optional<std::int64_t> total,
                          const std::string& unit, double elapsed_s) {
  if (!total || *total <= 0) return fmt::format("{}  {} {}  {}", label, done, unit, duration_text(elapsed_s));
  const double fraction = std::min(1.0, static_cast<double>(done) / static_cast<double>(*total));
  std::string line = fmt::format("{}  {}/{} {}  {:.0f} %", label, done, *total, unit, 100.0 * fraction);
  if (done > 0 && done < *total) {
    line += fmt::format("  ETA {}",
                        duration_text(elapsed_s * static_cast<double>(*total - done) / static_cast<double>(done)));
  }
  return line;
}

Progress::Progress(std::string label, std::optional<std::int64_t> total, std::string unit)
    : label_(std::move(label)),
      total_(total),
      unit_(std::move(unit)),
      shown_(::isatty(STDERR_FILENO) == 1 && spdlog::default_logger_raw()->should_log(spdlog::level::info)),
      start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { clear(); }

void Progress::clear() {
  // "\r" then erase to the end of the line (ANSI EL): the next output starts clean.
  if (drawn_) std::fputs("\r\033[K", stderr);
  drawn_ = false;
}

void Progress::update(std::int64_t done, std::int64_t total) {
  total_ = total;
  update(done);
}

void Progress::update(std::int64_t done) {
  if (!shown_) return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_draw_ < kRedrawInterval) return;
  last_draw_ = now;
  drawn_ = true;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  fmt::print(stderr, "\r\033[K{}", progress_line(label_, done, total_, unit_, elapsed));
  std::fflush(stderr);
}

}  // namespace showme
