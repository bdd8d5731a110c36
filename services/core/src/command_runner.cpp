#include "showme/core/command_runner.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <utility>

#include "showme/core/subprocess.hpp"

namespace showme {
namespace {

// Reads what is available on `fd` into `sink`; false once the writer has closed its end.
bool drain(int fd, std::string& sink) {
  std::array<char, 8192> chunk{};
  const ssize_t count = read(fd, chunk.data(), chunk.size());
  if (count > 0) {
    sink.append(chunk.data(), static_cast<std::size_t>(count));
    return true;
  }
  return count < 0 && (errno == EINTR || errno == EAGAIN);
}

}  // namespace

CommandResult run_command(const std::string& executable, const std::vector<std::string>& arguments,
                          std::chrono::seconds timeout) {
  SubprocessOptions options;
  options.executable = executable;
  options.arguments = arguments;
  options.standard_input = StreamTarget::null();
  options.standard_output = StreamTarget::pipe();
  options.standard_error = StreamTarget::pipe();
  Subprocess child(std::move(options));

  CommandResult result{-1, {}, {}};
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // Both pipes are read in one loop: a child that fills one while we block on the other would
  // otherwise deadlock against us.
  while (child.stdout_fd() >= 0 || child.stderr_fd() >= 0) {
    const auto remaining =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (remaining.count() <= 0) break;
    std::array<pollfd, 2> descriptors{pollfd{child.stdout_fd(), POLLIN, 0}, pollfd{child.stderr_fd(), POLLIN, 0}};
    const int ready = poll(descriptors.data(), descriptors.size(), static_cast<int>(remaining.count()));
    if (ready < 0) {
      if (errno == EINTR) continue;
      break;  // cannot read any further: the wait below still ends the child by the deadline
    }
    // A closed fd polls as -1, which poll ignores, so its revents stay 0.
    if ((descriptors[0].revents & (POLLIN | POLLHUP | POLLERR)) != 0 &&
        !drain(child.stdout_fd(), result.standard_output)) {
      child.close_stdout();
    }
    if ((descriptors[1].revents & (POLLIN | POLLHUP | POLLERR)) != 0 &&
        !drain(child.stderr_fd(), result.standard_error)) {
      child.close_stderr();
    }
  }
  // A child may close both pipes and keep running, hence a deadline here as well as in the reads.
  const auto remaining =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
  const auto status = child.wait_for(std::max(remaining, std::chrono::milliseconds(0)));
  result.exit_status = status ? *status : child.kill();
  return result;
}

}  // namespace showme
