// A child process owned by an object: the one fork/exec in the project. It is started from an
// argv (no PATH search, no shell), with its environment, working directory and standard streams
// chosen by the caller, and on every way out of its owner it is stopped (SIGTERM, then SIGKILL)
// and reaped, so no zombie and no stray process stays. It also dies with the process that
// started it (PR_SET_PDEATHSIG), should that one be killed before its destructors run.
//
// Fork a child before this process starts DDS: a child forked from a process with DDS threads
// would hold copies of their locks without the threads (exec clears that, but only once it ran).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace showme {

// Where one of the child's standard streams goes.
struct StreamTarget {
  enum class Kind { kInherit, kNull, kPipe, kFile, kStdout };
  Kind kind{Kind::kInherit};
  std::filesystem::path file;  // kFile: created or truncated

  [[nodiscard]] static StreamTarget inherit() { return {}; }
  [[nodiscard]] static StreamTarget null() { return {Kind::kNull, {}}; }
  // The parent reads it through Subprocess::stdout_fd() or stderr_fd().
  [[nodiscard]] static StreamTarget pipe() { return {Kind::kPipe, {}}; }
  [[nodiscard]] static StreamTarget to_file(std::filesystem::path path) { return {Kind::kFile, std::move(path)}; }
  // stderr only: into whatever stdout goes to (one pipe holds both, in the order written).
  [[nodiscard]] static StreamTarget same_as_stdout() { return {Kind::kStdout, {}}; }
};

struct SubprocessOptions {
  std::string executable;  // a path
  std::vector<std::string> arguments;
  // Set in the child's environment on top of this process's (NAME, value).
  std::vector<std::pair<std::string, std::string>> environment;
  std::filesystem::path working_directory;  // empty: this process's
  StreamTarget standard_input{StreamTarget::null()};
  StreamTarget standard_output{StreamTarget::inherit()};
  StreamTarget standard_error{StreamTarget::inherit()};
  // The child leads a process group of its own, so that terminate() and kill() reach what it
  // starts in turn.
  bool own_process_group{false};
};

class Subprocess {
 public:
  // The grace terminate() gives by default between SIGTERM and SIGKILL.
  static constexpr std::chrono::milliseconds kDefaultGrace{3000};

  // Starts the child. Throws Error when it cannot be started (no pipe, no fork, a file that
  // cannot be opened). A failed exec is not a throw: the child writes "<executable>: exec failed"
  // to its stderr and exits with status 127.
  explicit Subprocess(SubprocessOptions options);
  // Stops the child as terminate() does, with the grace given to set_destructor_grace().
  ~Subprocess();
  Subprocess(Subprocess&& other) noexcept;
  Subprocess& operator=(Subprocess&& other) noexcept;
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;

  [[nodiscard]] pid_t pid() const noexcept { return pid_; }
  // The parent's ends of the pipes (-1 unless the stream is StreamTarget::pipe()). The object
  // owns them; close_stdout() and close_stderr() close them early (on end of file).
  [[nodiscard]] int stdout_fd() const noexcept { return stdout_fd_; }
  [[nodiscard]] int stderr_fd() const noexcept { return stderr_fd_; }
  void close_stdout() noexcept;
  void close_stderr() noexcept;

  // The exit status once the child has ended: its exit code, or 128 + the signal number when a
  // signal ended it (as a shell reports it). Never blocks; nothing while the child runs.
  [[nodiscard]] std::optional<int> exit_status();
  // Waits up to `timeout` for the child to end; its status, or nothing (it keeps running).
  [[nodiscard]] std::optional<int> wait_for(std::chrono::milliseconds timeout);
  // Sends `signal_number` to the child (or to its group, with own_process_group), unless it
  // has already been reaped.
  void signal(int signal_number) noexcept;
  // SIGTERM, up to `grace` to end, then SIGKILL; the child is reaped either way. Its status.
  int terminate(std::chrono::milliseconds grace = kDefaultGrace) noexcept;
  // SIGKILL and reap. Its status.
  int kill() noexcept;
  // The grace the destructor gives (kDefaultGrace unless set).
  void set_destructor_grace(std::chrono::milliseconds grace) noexcept { destructor_grace_ = grace; }

 private:
  void release() noexcept;
  int reap_blocking() noexcept;

  pid_t pid_{-1};
  bool own_group_{false};
  int stdout_fd_{-1};
  int stderr_fd_{-1};
  std::optional<int> exit_status_;
  std::chrono::milliseconds destructor_grace_{kDefaultGrace};
};

}  // namespace showme
