// What a benchmark reads about a process and the machine from /proc: a service's resident memory
// and CPU time as it runs, sampled at an interval, their trend, and the CPU model for the record.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace showme::bench {

// Resident memory of a process in bytes (VmRSS of /proc/PID/status); nothing once it is gone.
[[nodiscard]] std::optional<double> resident_bytes(pid_t pid);

// CPU time a process has used so far, user and system, in seconds (/proc/PID/stat); nothing once
// it is gone.
[[nodiscard]] std::optional<double> cpu_seconds(pid_t pid);

// The CPU's model name from /proc/cpuinfo, for the record of a benchmark.
[[nodiscard]] std::string cpu_model_name();

// One reading of a process: its resident memory and the CPU time it has used so far, at t_s
// seconds into the benchmark.
struct ProcessSample {
  double t_s;
  double rss_bytes;
  double cpu_s;
};

// Reads a process every `interval_s` seconds of the benchmark's clock, when polled: the benchmark's
// loop calls poll() as often as it likes, and a reading is taken when one is due. Not thread safe.
class ProcessSampler {
 public:
  ProcessSampler(pid_t pid, double interval_s) : pid_(pid), interval_s_(interval_s) {}

  // Takes a reading when `now_s` has reached the next one due (the first at 0); a process gone
  // gives none, and the next is due an interval later either way.
  void poll(double now_s);

  [[nodiscard]] const std::vector<ProcessSample>& samples() const noexcept { return samples_; }

 private:
  pid_t pid_;
  double interval_s_;
  double next_s_{0.0};
  std::vector<ProcessSample> samples_;
};

// Least-squares slope of the resident memory of the samples within [from_s, to_s], in bytes per
// second; NaN with fewer than two samples there.
[[nodiscard]] double rss_slope(const std::vector<ProcessSample>& samples, double from_s, double to_s);

}  // namespace showme::bench
