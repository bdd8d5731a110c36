#include "showme/bench/process_usage.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace showme::bench {

std::optional<double> resident_bytes(pid_t pid) {
  std::ifstream status(fmt::format("/proc/{}/status", pid));
  std::string line;
  while (std::getline(status, line)) {
    if (line.starts_with("VmRSS:")) return 1024.0 * std::strtod(line.c_str() + 6, nullptr);  // the kernel writes kB
  }
  return std::nullopt;
}

std::optional<double> cpu_seconds(pid_t pid) {
  std::ifstream stat(fmt::format("/proc/{}/stat", pid));
  std::string text;
  if (!std::getline(stat, text)) return std::nullopt;
  // The command name (field 2) is in parentheses and may hold spaces: count fields after it.
  const auto close = text.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream fields(text.substr(close + 1));
  std::string field;
  double ticks = 0.0;
  for (int index = 3; index <= 15 && fields >> field; ++index) {
    if (index == 14 || index == 15) ticks += std::strtod(field.c_str(), nullptr);  // utime, stime
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

std::string cpu_model_name() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.starts_with("model name")) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  return "unknown";
}

void ProcessSampler::poll(double now_s) {
  if (now_s < next_s_) return;
  const auto bytes = resident_bytes(pid_);
  const auto cpu = cpu_seconds(pid_);
  if (bytes && cpu) samples_.push_back({now_s, *bytes, *cpu});
  next_s_ += interval_s_;
}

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

}  // namespace showme::bench
