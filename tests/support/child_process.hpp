// A child process owned by a test: core's Subprocess with its stdout readable line by line,
// killed (SIGTERM, then SIGKILL) and reaped on destruction, and killed by the kernel too if the
// test itself dies, so no test leaves a process behind.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "showme/core/subprocess.hpp"

namespace showme::testing {

class ChildProcess {
 public:
  ChildProcess(const std::string& executable, const std::vector<std::string>& arguments);
  ~ChildProcess();
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The next line the child printed, or nothing when the timeout passed or the child closed stdout.
  [[nodiscard]] std::optional<std::string> read_line(std::chrono::milliseconds timeout);
  // Reads lines until one equals `line`; false on timeout or end of output.
  [[nodiscard]] bool wait_for_line(const std::string& line, std::chrono::milliseconds timeout);
  // Waits for the child to exit; its exit status, or nothing on timeout (it keeps running).
  [[nodiscard]] std::optional<int> wait_for_exit(std::chrono::milliseconds timeout);
  void terminate();

  [[nodiscard]] pid_t pid() const noexcept { return process_.pid(); }
  [[nodiscard]] const std::vector<std::string>& lines() const noexcept { return lines_; }

 private:
  Subprocess process_;
  std::string buffer_;
  std::vector<std::string> lines_;
};

// Processes whose parent is this process (to check that a test left none behind).
[[nodiscard]] std::vector<pid_t> child_processes_of_this_process();

// Sets CYCLONEDDS_URI to the project's loopback configuration: tests never reach beyond 127.0.0.1.
void use_loopback_dds_configuration();

}  // namespace showme::testing
