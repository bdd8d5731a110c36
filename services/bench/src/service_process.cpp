#include "showme/bench/service_process.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <utility>

#include "showme/core/error.hpp"

namespace showme::bench {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kKeptLines = 20;
constexpr std::chrono::milliseconds kTerminateGrace{5000};

[[nodiscard]] fs::path own_directory() {
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : executable.parent_path();
}

SubprocessOptions options_of(const std::string& executable, const std::vector<std::string>& arguments) {
  SubprocessOptions options;
  options.executable = executable;
  options.arguments = arguments;
  options.standard_input = StreamTarget::null();
  options.standard_output = StreamTarget::pipe();
  options.standard_error = StreamTarget::same_as_stdout();
  return options;
}

}  // namespace

ServiceProcess::ServiceProcess(const std::string& executable, const std::vector<std::string>& arguments)
    : name_(fs::path(executable).filename().string()), process_(options_of(executable, arguments)) {
  process_.set_destructor_grace(kTerminateGrace);
  reader_ = std::jthread([this] { drain(); });
}

ServiceProcess::~ServiceProcess() {
  // Stopped first: the reader sees end of file once the child is gone, and then it is joined.
  (void)process_.terminate(kTerminateGrace);
  if (reader_.joinable()) reader_.join();
}

void ServiceProcess::drain() {
  std::array<char, 4096> chunk{};
  std::string partial;
  const int fd = process_.stdout_fd();
  while (true) {
    const ssize_t count = read(fd, chunk.data(), chunk.size());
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

std::optional<int> ServiceProcess::exit_status() { return process_.exit_status(); }

std::string ServiceProcess::last_lines() const {
  std::lock_guard lock(mutex_);
  std::string text;
  for (const auto& line : lines_) text += (text.empty() ? "" : " | ") + line;
  return text;
}

std::string sibling_executable(const std::string& name) {
  const fs::path path = own_directory() / name;
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    throw InvalidInputError(
        fmt::format("{}: not found beside the showme binary (build the target {})", path.string(), name));
  }
  return path.string();
}

std::string use_dds_configuration() {
  if (const char* uri = std::getenv("CYCLONEDDS_URI"); uri != nullptr && *uri != '\0') return uri;
  const fs::path directory = own_directory();
  const std::vector<fs::path> candidates{
      fs::current_path() / "deploy" / "cyclonedds" / "loopback.xml",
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
  throw InvalidInputError(
      fmt::format("CYCLONEDDS_URI is not set and no loopback configuration was found (looked for {}): set "
                  "CYCLONEDDS_URI or run from the checkout",
                  candidates.front().string()));
}

}  // namespace showme::bench
