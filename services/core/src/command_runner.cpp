#include "showme/core/command_runner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <thread>
#include <utility>

#include "showme/core/error.hpp"

namespace showme {
namespace {

// Closes the descriptor on every path out, exceptions included, so a failed run leaks nothing.
class FileDescriptor {
 public:
  FileDescriptor() = default;
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() { reset(); }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  FileDescriptor(FileDescriptor&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  FileDescriptor& operator=(FileDescriptor&& other) noexcept {
    if (this != &other) {
      reset();
      fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
  }

  [[nodiscard]] int get() const noexcept { return fd_; }
  [[nodiscard]] bool is_open() const noexcept { return fd_ >= 0; }
  void reset() noexcept {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
  }

 private:
  int fd_{-1};
};

struct Pipe {
  FileDescriptor read_end;
  FileDescriptor write_end;
};

Pipe make_pipe() {
  // O_CLOEXEC so that a child started concurrently by another thread does not inherit our ends and
  // keep the pipe open after our child exits.
  std::array<int, 2> fds{};
  if (pipe2(fds.data(), O_CLOEXEC) != 0) throw Error(std::string("pipe2: ") + std::strerror(errno));
  return {FileDescriptor(fds[0]), FileDescriptor(fds[1])};
}

int status_of(int wait_status) {
  if (WIFEXITED(wait_status)) return WEXITSTATUS(wait_status);
  if (WIFSIGNALED(wait_status)) return 128 + WTERMSIG(wait_status);
  return -1;
}

// Waits for the child until `deadline`, then kills it; either way it is reaped, so no zombie stays.
// A child may close both pipes and keep running, hence a deadline here as well as in the reads.
int reap(pid_t pid, std::chrono::steady_clock::time_point deadline) {
  int wait_status = 0;
  while (true) {
    const pid_t result = waitpid(pid, &wait_status, WNOHANG);
    if (result == pid) return status_of(wait_status);
    if (result < 0 && errno != EINTR) return -1;
    if (std::chrono::steady_clock::now() >= deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  while (waitpid(pid, &wait_status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return status_of(wait_status);
}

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
  // Everything the child needs is built before fork: between fork and exec only async-signal-safe
  // calls are allowed.
  std::vector<std::string> argv_storage{executable};
  argv_storage.insert(argv_storage.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  argv.reserve(argv_storage.size() + 1);
  for (auto& argument : argv_storage) argv.push_back(argument.data());
  argv.push_back(nullptr);
  static constexpr char kExecFailed[] = "run_command: exec failed\n";

  Pipe out = make_pipe();
  Pipe err = make_pipe();
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw Error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // the parent died before prctl took effect
    const int null_input = open("/dev/null", O_RDONLY);
    if (null_input >= 0) dup2(null_input, STDIN_FILENO);
    dup2(out.write_end.get(), STDOUT_FILENO);
    dup2(err.write_end.get(), STDERR_FILENO);
    execv(executable.c_str(), argv.data());
    const ssize_t ignored = write(STDERR_FILENO, kExecFailed, sizeof kExecFailed - 1);
    (void)ignored;
    _exit(127);
  }
  // Our copies of the write ends must go, or the reads below never see end of file.
  out.write_end.reset();
  err.write_end.reset();

  CommandResult result{-1, {}, {}};
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // Both pipes are read in one loop: a child that fills one while we block on the other would
  // otherwise deadlock against us.
  while (out.read_end.is_open() || err.read_end.is_open()) {
    const auto remaining =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (remaining.count() <= 0) break;
    std::array<pollfd, 2> descriptors{pollfd{out.read_end.get(), POLLIN, 0}, pollfd{err.read_end.get(), POLLIN, 0}};
    const int ready = poll(descriptors.data(), descriptors.size(), static_cast<int>(remaining.count()));
    if (ready < 0) {
      if (errno == EINTR) continue;
      break;  // cannot read any further: reap() below still ends the child by the deadline
    }
    // A closed fd polls as -1, which poll ignores, so its revents stay 0.
    if ((descriptors[0].revents & (POLLIN | POLLHUP | POLLERR)) != 0 && !drain(out.read_end.get(), result.standard_output)) {
      out.read_end.reset();
    }
    if ((descriptors[1].revents & (POLLIN | POLLHUP | POLLERR)) != 0 && !drain(err.read_end.get(), result.standard_error)) {
      err.read_end.reset();
    }
  }
  result.exit_status = reap(pid, deadline);
  return result;
}

}  // namespace showme
