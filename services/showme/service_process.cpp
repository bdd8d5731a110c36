#include "service_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "showme/core/error.hpp"

namespace showme::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kKeptLines = 20;
constexpr std::chrono::milliseconds kTerminateGrace{5000};

int status_of(int wait_status) {
  if (WIFEXITED(wait_status)) return WEXITSTATUS(wait_status);
  if (WIFSIGNALED(wait_status)) return 128 + WTERMSIG(wait_status);
  return -1;
}

[[nodiscard]] fs::path own_directory() {
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : executable.parent_path();
}

}  // namespace

ServiceProcess::ServiceProcess(const std::string& executable, const std::vector<std::string>& arguments)
    : name_(fs::path(executable).filename().string()) {
  std::array<int, 2> fds{};
  if (pipe2(fds.data(), O_CLOEXEC) != 0) throw Error(fmt::format("pipe2 for {}: {}", name_, std::strerror(errno)));
  // Built before fork: between fork and exec only async-signal-safe calls are allowed.
  std::vector<std::string> argv_storage{executable};
  argv_storage.insert(argv_storage.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& argument : argv_storage) argv.push_back(argument.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ < 0) {
    close(fds[0]);
    close(fds[1]);
    throw Error(fmt::format("fork for {}: {}", name_, std::strerror(errno)));
  }
  if (pid_ == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // the parent died before prctl took effect
    const int null_input = open("/dev/null", O_RDONLY);
    if (null_input >= 0) dup2(null_input, STDIN_FILENO);
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    execv(executable.c_str(), argv.data());
    _exit(127);
  }
  close(fds[1]);
  stdout_fd_ = fds[0];
  reader_ = std::thread([this] { drain(); });
}

ServiceProcess::~ServiceProcess() {
  stop();
  if (reader_.joinable()) reader_.join();
  if (stdout_fd_ >= 0) close(stdout_fd_);
}

void ServiceProcess::drain() {
  std::array<char, 4096> chunk{};
  std::string partial;
  while (true) {
    const ssize_t count = read(stdout_fd_, chunk.data(), chunk.size());
    if (count < 0 && errno == EINTR) continue;
    if (count <= 0) break;
    partial.append(chunk.data(), static_cast<std::size_t>(count));
    std::lock_guard lock(mutex_);
    for (auto newline = partial.find('\n'); newline != std::string::npos; newline = partial.find('\n')) {
      lines_.push_back(partial.substr(0, newline));
      partial.erase(0, newline + 1);
      ++lines_seen_;
      if (lines_.size() > kKeptLines) lines_.pop_front();
    }
    line_ready_.notify_all();
  }
  std::lock_guard lock(mutex_);
  closed_ = true;
  line_ready_.notify_all();
}

bool ServiceProcess::wait_for_line_starting(std::string_view prefix, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::unique_lock lock(mutex_);
  // Only lines not yet looked at: the kept ones are the last few, numbered by lines_seen_.
  std::size_t looked_at = lines_seen_ - lines_.size();
  while (true) {
    const std::size_t first_kept = lines_seen_ - lines_.size();
    for (std::size_t index = std::max(looked_at, first_kept); index < lines_seen_; ++index) {
      if (lines_[index - first_kept].starts_with(prefix)) return true;
    }
    looked_at = lines_seen_;
    if (closed_) return false;
    if (line_ready_.wait_until(lock, deadline) == std::cv_status::timeout && lines_seen_ == looked_at) return false;
  }
}

std::optional<int> ServiceProcess::exit_status() {
  if (exit_status_ || pid_ < 0) return exit_status_;
  int wait_status = 0;
  if (waitpid(pid_, &wait_status, WNOHANG) == pid_) exit_status_ = status_of(wait_status);
  return exit_status_;
}

std::string ServiceProcess::last_lines() const {
  std::lock_guard lock(mutex_);
  std::string text;
  for (const auto& line : lines_) text += (text.empty() ? "" : " | ") + line;
  return text;
}

void ServiceProcess::stop() noexcept {
  if (pid_ < 0 || exit_status()) return;
  kill(pid_, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + kTerminateGrace;
  while (!exit_status() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (exit_status()) return;
  kill(pid_, SIGKILL);
  int wait_status = 0;
  while (waitpid(pid_, &wait_status, 0) < 0 && errno == EINTR) {
  }
  exit_status_ = status_of(wait_status);
}

std::string sibling_executable(const std::string& name) {
  const fs::path path = own_directory() / name;
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    throw InvalidInputError(fmt::format("{}: not found beside the showme binary (build the target {})", path.string(), name));
  }
  return path.string();
}

std::string use_dds_configuration() {
  if (const char* uri = std::getenv("CYCLONEDDS_URI"); uri != nullptr && *uri != '\0') return uri;
  const fs::path directory = own_directory();
  const std::vector<fs::path> candidates{fs::current_path() / "deploy" / "cyclonedds" / "loopback.xml",
                                         directory.parent_path() / "share" / "showme" / "cyclonedds" / "loopback.xml",
                                         directory.parent_path().parent_path() / "deploy" / "cyclonedds" / "loopback.xml"};
  for (const auto& candidate : candidates) {
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) {
      const std::string uri = "file://" + fs::absolute(candidate).lexically_normal().string();
      ::setenv("CYCLONEDDS_URI", uri.c_str(), 1);
      return uri;
    }
  }
  throw InvalidInputError(fmt::format(
      "CYCLONEDDS_URI is not set and no loopback configuration was found (looked for {}): set CYCLONEDDS_URI or run from the checkout",
      candidates.front().string()));
}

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

}  // namespace showme::cli
