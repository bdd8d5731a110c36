// A showme service run by a benchmark as a child process: the real binary, found beside the
// `showme` binary, on the benchmark's DDS configuration. It is a core Subprocess, so it is stopped
// (SIGTERM, then SIGKILL) and reaped on every way out of its owner, and killed by the kernel if
// this process dies first: a benchmark never leaves a service running. Its stdout and stderr (its
// log) are read by the owner, so that the benchmark's output stays its own and a failure can
// quote them.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "showme/core/subprocess.hpp"

namespace showme::bench {

class ServiceProcess {
 public:
  // Throws Error when the child cannot be started.
  ServiceProcess(const std::string& executable, const std::vector<std::string>& arguments);
  ~ServiceProcess();
  ServiceProcess(const ServiceProcess&) = delete;
  ServiceProcess& operator=(const ServiceProcess&) = delete;
  ServiceProcess(ServiceProcess&&) = delete;
  ServiceProcess& operator=(ServiceProcess&&) = delete;

  // Waits until the child printed a line starting with `prefix`; false on timeout or when it
  // closed its stdout (exited) first.
  [[nodiscard]] bool wait_for_line_starting(std::string_view prefix, std::chrono::milliseconds timeout);
  // The exit status (128 + signal when a signal ended it) once the child has exited; nothing while
  // it runs.
  [[nodiscard]] std::optional<int> exit_status();
  // The child's last lines of output, for a message when it failed.
  [[nodiscard]] std::string last_lines() const;

  [[nodiscard]] pid_t pid() const noexcept { return process_.pid(); }
  [[nodiscard]] const std::string& name() const noexcept { return name_; }

 private:
  void drain();

  std::string name_;
  Subprocess process_;
  // The child's stdout is read all the time by `reader_`: a service that logs to a pipe nobody
  // empties blocks once the pipe is full, and would be measured stalled.
  mutable std::mutex mutex_;
  std::condition_variable line_ready_;
  std::deque<std::string> lines_;  // the last kKeptLines lines
  std::size_t lines_seen_{0};
  bool closed_{false};
  std::jthread reader_;
};

// `name` in the directory of the running `showme` binary, where the build and the install put
// every service. Throws InvalidInputError when it is not there.
[[nodiscard]] std::string sibling_executable(const std::string& name);

// Makes sure this process and the services it starts use a known DDS configuration: the user's
// CYCLONEDDS_URI when set, else the project's loopback file (from the checkout or the install),
// never Cyclone's built-in default of every interface and multicast. Returns the URI in use;
// throws InvalidInputError when no loopback file is found.
std::string use_dds_configuration();

}  // namespace showme::bench
