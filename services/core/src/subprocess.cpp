#include "showme/core/subprocess.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <map>
#include <thread>

#include "showme/core/error.hpp"

extern char** environ;  // NOLINT: POSIX declares it nowhere else

namespace showme {
namespace {

// Closes the descriptor on every path out of the constructor, so a failed start leaks nothing.
class Descriptor {
 public:
  Descriptor() = default;
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() { reset(); }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  Descriptor(Descriptor&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  Descriptor& operator=(Descriptor&& other) noexcept {
    if (this != &other) {
      reset();
      fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
  }

  [[nodiscard]] int get() const noexcept { return fd_; }
  [[nodiscard]] int release() noexcept { return std::exchange(fd_, -1); }
  void reset() noexcept {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_{-1};
};

[[noreturn]] void fail(const std::string& what, const std::string& executable) {
  throw Error(what + " for " + executable + ": " + std::strerror(errno));
}

// The child's end (and, for a pipe, the parent's end) of one standard stream. Every descriptor is
// O_CLOEXEC: a child started at the same time by another thread must not inherit our ends and
// keep a pipe open after our child exits.
struct StreamEnds {
  Descriptor child;
  Descriptor parent;
};

StreamEnds open_stream(const StreamTarget& target, int flags_for_file, const std::string& executable) {
  StreamEnds ends;
  switch (target.kind) {
    case StreamTarget::Kind::kInherit:
    case StreamTarget::Kind::kStdout:
      break;
    case StreamTarget::Kind::kNull: {
      ends.child = Descriptor(::open("/dev/null", (flags_for_file == O_RDONLY ? O_RDONLY : O_WRONLY) | O_CLOEXEC));
      if (ends.child.get() < 0) fail("open /dev/null", executable);
      break;
    }
    case StreamTarget::Kind::kFile: {
      ends.child = Descriptor(::open(target.file.c_str(), flags_for_file | O_CLOEXEC, 0644));
      if (ends.child.get() < 0) fail("open " + target.file.string(), executable);
      break;
    }
    case StreamTarget::Kind::kPipe: {
      std::array<int, 2> fds{};
      if (::pipe2(fds.data(), O_CLOEXEC) != 0) fail("pipe2", executable);
      const bool child_reads = flags_for_file == O_RDONLY;
      ends.child = Descriptor(child_reads ? fds[0] : fds[1]);
      ends.parent = Descriptor(child_reads ? fds[1] : fds[0]);
      break;
    }
  }
  return ends;
}

int status_of(int wait_status) {
  if (WIFEXITED(wait_status)) return WEXITSTATUS(wait_status);
  if (WIFSIGNALED(wait_status)) return 128 + WTERMSIG(wait_status);
  return -1;
}

}  // namespace

Subprocess::Subprocess(SubprocessOptions options) : own_group_(options.own_process_group) {
  const std::string& executable = options.executable;
  if (options.standard_input.kind == StreamTarget::Kind::kStdout ||
      options.standard_output.kind == StreamTarget::Kind::kStdout) {
    throw InvalidInputError("Subprocess: only stderr can go where stdout goes");
  }
  // Everything the child needs is built before fork: between fork and exec only
  // async-signal-safe calls are allowed.
  std::vector<std::string> argv_storage{executable};
  argv_storage.insert(argv_storage.end(), options.arguments.begin(), options.arguments.end());
  std::vector<char*> argv;
  argv.reserve(argv_storage.size() + 1);
  for (auto& argument : argv_storage) argv.push_back(argument.data());
  argv.push_back(nullptr);
  std::vector<std::string> environment_storage;
  std::vector<char*> environment;
  if (!options.environment.empty()) {
    std::map<std::string, std::string> variables;
    for (char** entry = environ; *entry != nullptr; ++entry) {
      const std::string text(*entry);
      const auto equals = text.find('=');
      if (equals != std::string::npos) variables[text.substr(0, equals)] = text.substr(equals + 1);
    }
    for (const auto& [name, value] : options.environment) variables[name] = value;
    for (const auto& [name, value] : variables) environment_storage.push_back(name + "=" + value);
    for (auto& entry : environment_storage) environment.push_back(entry.data());
    environment.push_back(nullptr);
  }
  const std::string directory = options.working_directory.string();
  const std::string exec_failed = executable + ": exec failed\n";

  StreamEnds input = open_stream(options.standard_input, O_RDONLY, executable);
  StreamEnds output = open_stream(options.standard_output, O_WRONLY | O_CREAT | O_TRUNC, executable);
  StreamEnds error = open_stream(options.standard_error, O_WRONLY | O_CREAT | O_TRUNC, executable);
  const bool error_to_output = options.standard_error.kind == StreamTarget::Kind::kStdout;
  const bool new_group = options.own_process_group;

  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) fail("fork", executable);
  if (pid_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl took effect
    if (new_group) ::setpgid(0, 0);
    // dup2 clears O_CLOEXEC on the copy, so the standard streams survive exec.
    if (input.child.get() >= 0) ::dup2(input.child.get(), STDIN_FILENO);
    if (output.child.get() >= 0) ::dup2(output.child.get(), STDOUT_FILENO);
    if (error_to_output) {
      ::dup2(STDOUT_FILENO, STDERR_FILENO);
    } else if (error.child.get() >= 0) {
      ::dup2(error.child.get(), STDERR_FILENO);
    }
    if (!directory.empty() && ::chdir(directory.c_str()) != 0) ::_exit(127);
    if (environment.empty()) {
      ::execv(executable.c_str(), argv.data());
    } else {
      ::execve(executable.c_str(), argv.data(), environment.data());
    }
    const ssize_t ignored = ::write(STDERR_FILENO, exec_failed.data(), exec_failed.size());
    (void)ignored;
    ::_exit(127);
  }
  // Also set from here: a signal to the group must not race the child's own setpgid.
  if (new_group) ::setpgid(pid_, pid_);
  // The child's ends close here with `input`, `output` and `error`: were our copies of the write
  // ends kept, a read would never see end of file.
  if (input.parent.get() >= 0) ::close(input.parent.release());  // no stdin writer in this API
  stdout_fd_ = output.parent.release();
  stderr_fd_ = error.parent.release();
}

Subprocess::~Subprocess() { release(); }

Subprocess::Subprocess(Subprocess&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)),
      own_group_(other.own_group_),
      stdout_fd_(std::exchange(other.stdout_fd_, -1)),
      stderr_fd_(std::exchange(other.stderr_fd_, -1)),
      exit_status_(std::exchange(other.exit_status_, std::nullopt)),
      destructor_grace_(other.destructor_grace_) {}

Subprocess& Subprocess::operator=(Subprocess&& other) noexcept {
  if (this != &other) {
    release();
    pid_ = std::exchange(other.pid_, -1);
    own_group_ = other.own_group_;
    stdout_fd_ = std::exchange(other.stdout_fd_, -1);
    stderr_fd_ = std::exchange(other.stderr_fd_, -1);
    exit_status_ = std::exchange(other.exit_status_, std::nullopt);
    destructor_grace_ = other.destructor_grace_;
  }
  return *this;
}

void Subprocess::release() noexcept {
  if (pid_ > 0) (void)terminate(destructor_grace_);
  close_stdout();
  close_stderr();
  pid_ = -1;
}

void Subprocess::close_stdout() noexcept {
  if (stdout_fd_ >= 0) ::close(stdout_fd_);
  stdout_fd_ = -1;
}

void Subprocess::close_stderr() noexcept {
  if (stderr_fd_ >= 0) ::close(stderr_fd_);
  stderr_fd_ = -1;
}

std::optional<int> Subprocess::exit_status() {
  if (exit_status_ || pid_ <= 0) return exit_status_;
  int wait_status = 0;
  pid_t result = 0;
  do {
    result = ::waitpid(pid_, &wait_status, WNOHANG);
  } while (result < 0 && errno == EINTR);
  if (result == pid_) exit_status_ = status_of(wait_status);
  return exit_status_;
}

std::optional<int> Subprocess::wait_for(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    if (const auto status = exit_status(); status || pid_ <= 0) return status;
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void Subprocess::signal(int signal_number) noexcept {
  if (pid_ <= 0 || exit_status_) return;
  // A group of our own reaches what the child started; ::kill on the child alone otherwise.
  if (own_group_ && ::kill(-pid_, signal_number) == 0) return;
  ::kill(pid_, signal_number);
}

int Subprocess::reap_blocking() noexcept {
  int wait_status = 0;
  while (::waitpid(pid_, &wait_status, 0) < 0) {
    if (errno != EINTR) return exit_status_.value_or(-1);
  }
  exit_status_ = status_of(wait_status);
  return *exit_status_;
}

int Subprocess::terminate(std::chrono::milliseconds grace) noexcept {
  if (pid_ <= 0) return -1;
  if (const auto status = exit_status()) return *status;
  signal(SIGTERM);
  if (const auto status = wait_for(grace)) return *status;
  return kill();
}

int Subprocess::kill() noexcept {
  if (pid_ <= 0) return -1;
  if (const auto status = exit_status()) return *status;
  signal(SIGKILL);
  return reap_blocking();
}

}  // namespace showme
