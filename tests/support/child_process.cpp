#include "child_process.hpp"

#include <poll.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace showme::testing {

namespace {

constexpr std::chrono::milliseconds kTerminateGrace{3000};

SubprocessOptions options_of(const std::string& executable, const std::vector<std::string>& arguments) {
  SubprocessOptions options;
  options.executable = executable;
  options.arguments = arguments;
  options.standard_input = StreamTarget::inherit();
  options.standard_output = StreamTarget::pipe();
  return options;
}

}  // namespace

ChildProcess::ChildProcess(const std::string& executable, const std::vector<std::string>& arguments)
    : process_(options_of(executable, arguments)) {
  process_.set_destructor_grace(kTerminateGrace);
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept = default;

ChildProcess::~ChildProcess() = default;

std::optional<std::string> ChildProcess::read_line(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const auto newline = buffer_.find('\n');
    if (newline != std::string::npos) {
      std::string line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      lines_.push_back(line);
      return line;
    }
    const auto remaining =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (remaining.count() <= 0 || process_.stdout_fd() < 0) return std::nullopt;
    pollfd descriptor{process_.stdout_fd(), POLLIN, 0};
    const int ready = poll(&descriptor, 1, static_cast<int>(remaining.count()));
    if (ready <= 0) continue;
    char chunk[4096];
    const ssize_t count = read(process_.stdout_fd(), chunk, sizeof chunk);
    if (count <= 0) {
      process_.close_stdout();
      return std::nullopt;
    }
    buffer_.append(chunk, static_cast<std::size_t>(count));
  }
}

bool ChildProcess::wait_for_line(const std::string& line, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const auto remaining =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (remaining.count() <= 0) return false;
    const auto next = read_line(remaining);
    if (!next) return false;
    if (*next == line) return true;
  }
}

std::optional<int> ChildProcess::wait_for_exit(std::chrono::milliseconds timeout) { return process_.wait_for(timeout); }

void ChildProcess::terminate() { (void)process_.terminate(kTerminateGrace); }

std::vector<pid_t> child_processes_of_this_process() {
  std::vector<pid_t> children;
  const pid_t self = getpid();
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream status(entry.path() / "status");
    std::string line;
    while (std::getline(status, line)) {
      if (line.rfind("PPid:", 0) == 0) {
        if (std::atoi(line.c_str() + 5) == self) children.push_back(std::atoi(name.c_str()));
        break;
      }
    }
  }
  return children;
}

void use_loopback_dds_configuration() { setenv("CYCLONEDDS_URI", "file://" SHOWME_LOOPBACK_CONFIG, 1); }

}  // namespace showme::testing
