// core's Subprocess and run_command against /bin/sh: streams to pipes and files, environment and
// working directory, exit statuses as a shell reports them, and no child left behind by a
// destructor, a timeout or a process group.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "showme/core/command_runner.hpp"
#include "showme/core/subprocess.hpp"

namespace showme::testing {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

SubprocessOptions shell(const std::string& script) {
  SubprocessOptions options;
  options.executable = "/bin/sh";
  options.arguments = {"-c", script};
  return options;
}

// Everything the child writes to `fd` until it closes it.
std::string read_all(int fd) {
  std::string text;
  char chunk[4096];
  while (true) {
    pollfd descriptor{fd, POLLIN, 0};
    if (poll(&descriptor, 1, 10'000) <= 0) return text + "<timeout>";
    const ssize_t count = read(fd, chunk, sizeof chunk);
    if (count <= 0) return text;
    text.append(chunk, static_cast<std::size_t>(count));
  }
}

std::string file_text(const fs::path& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// The state letter of /proc/PID/stat ('Z' for a zombie), or nothing once the process is reaped.
std::optional<char> state_of(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return std::nullopt;
  const auto close = text.rfind(')');
  if (close == std::string::npos || text.size() <= close + 2) return std::nullopt;
  return text[close + 2];
}

// Waits up to 2 s for `done` to hold of the process's state.
template <class Done>
bool within_two_seconds(pid_t pid, Done done) {
  for (int i = 0; i < 200; ++i) {
    if (done(state_of(pid))) return true;
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

// Reaped: no zombie left behind by its parent (this process).
bool reaped(pid_t pid) {
  return within_two_seconds(pid, [](std::optional<char> state) { return !state; });
}

// Not running: reaped, or a zombie waiting for whichever process adopted it.
bool dead(pid_t pid) {
  return within_two_seconds(pid, [](std::optional<char> state) { return !state || *state == 'Z'; });
}

fs::path scratch_directory() {
  const fs::path directory = fs::temp_directory_path() / ("showme_test_subprocess_" + std::to_string(getpid()));
  fs::create_directories(directory);
  return directory;
}

TEST(RunCommand, CapturesStdoutAndStderrApartWithTheExitCode) {
  const auto result = run_command("/bin/sh", {"-c", "echo out; echo err >&2; exit 3"}, 10s);
  EXPECT_EQ(result.exit_status, 3);
  EXPECT_EQ(result.standard_output, "out\n");
  EXPECT_EQ(result.standard_error, "err\n");
}

TEST(RunCommand, KillsAChildStillRunningAtTheTimeout) {
  const auto begin = std::chrono::steady_clock::now();
  const auto result = run_command("/bin/sh", {"-c", "echo started; exec sleep 30"}, 1s);
  EXPECT_EQ(result.exit_status, 128 + SIGKILL);
  EXPECT_EQ(result.standard_output, "started\n");
  EXPECT_LT(std::chrono::steady_clock::now() - begin, 10s);
}

TEST(RunCommand, AFailedExecReports127) {
  const auto result = run_command("/nonexistent/program", {}, 10s);
  EXPECT_EQ(result.exit_status, 127);
  EXPECT_NE(result.standard_error.find("exec failed"), std::string::npos) << result.standard_error;
}

TEST(RunCommand, ReadsFromDevNull) {
  const auto result = run_command("/bin/sh", {"-c", "cat; echo done"}, 10s);
  EXPECT_EQ(result.exit_status, 0);
  EXPECT_EQ(result.standard_output, "done\n");
}

TEST(Subprocess, SetsTheEnvironmentAndTheWorkingDirectory) {
  const fs::path directory = fs::canonical(scratch_directory());
  auto options = shell("echo \"$SHOWME_SUBPROCESS_TEST\"; pwd; echo \"${HOME:+home is kept}\"");
  options.environment = {{"SHOWME_SUBPROCESS_TEST", "a value"}};
  options.working_directory = directory;
  options.standard_output = StreamTarget::pipe();
  ::setenv("HOME", "/root", 0);
  Subprocess child(std::move(options));
  EXPECT_EQ(read_all(child.stdout_fd()), "a value\n" + directory.string() + "\nhome is kept\n");
  EXPECT_EQ(child.wait_for(10s), 0);
  fs::remove_all(directory);
}

TEST(Subprocess, WritesStdoutAndStderrToOneFileInOrder) {
  const fs::path directory = scratch_directory();
  auto options = shell("echo one; echo two >&2; echo three");
  options.standard_output = StreamTarget::to_file(directory / "log.txt");
  options.standard_error = StreamTarget::same_as_stdout();
  Subprocess child(std::move(options));
  EXPECT_EQ(child.stdout_fd(), -1);
  EXPECT_EQ(child.wait_for(10s), 0);
  EXPECT_EQ(file_text(directory / "log.txt"), "one\ntwo\nthree\n");
  fs::remove_all(directory);
}

TEST(Subprocess, ReportsASignalAs128PlusItsNumber) {
  auto options = shell("exec sleep 30");
  Subprocess child(std::move(options));
  EXPECT_EQ(child.wait_for(50ms), std::nullopt);
  EXPECT_EQ(child.exit_status(), std::nullopt);
  EXPECT_EQ(child.terminate(), 128 + SIGTERM);
  EXPECT_EQ(child.exit_status(), 128 + SIGTERM);
}

TEST(Subprocess, KillsAChildThatIgnoresSigtermAfterTheGrace) {
  auto options = shell("trap '' TERM; echo ready; while :; do sleep 1; done");
  options.standard_output = StreamTarget::pipe();
  Subprocess child(std::move(options));
  char first[6] = {};
  ASSERT_EQ(read(child.stdout_fd(), first, 6), 6);  // the trap is set
  const auto begin = std::chrono::steady_clock::now();
  EXPECT_EQ(child.terminate(300ms), 128 + SIGKILL);
  const auto took = std::chrono::steady_clock::now() - begin;
  EXPECT_GE(took, 300ms);
  EXPECT_LT(took, 5s);
}

TEST(Subprocess, TheDestructorStopsAndReapsTheChild) {
  pid_t pid = -1;
  {
    Subprocess child(shell("exec sleep 30"));
    pid = child.pid();
    ASSERT_GT(pid, 0);
  }
  EXPECT_TRUE(reaped(pid));
}

TEST(Subprocess, AProcessGroupOfItsOwnTakesTheGrandchildrenAlong) {
  auto options = shell("sleep 30 & echo $!; wait");
  options.standard_output = StreamTarget::pipe();
  options.own_process_group = true;
  Subprocess child(std::move(options));
  std::string line;
  char c = 0;
  while (read(child.stdout_fd(), &c, 1) == 1 && c != '\n') line += c;
  const pid_t grandchild = std::stoi(line);
  EXPECT_EQ(getpgid(grandchild), child.pid());
  EXPECT_EQ(child.terminate(), 128 + SIGTERM);
  EXPECT_TRUE(dead(grandchild));
}

TEST(Subprocess, MovesOwnership) {
  Subprocess first(shell("exec sleep 30"));
  const pid_t pid = first.pid();
  Subprocess second(std::move(first));
  EXPECT_EQ(second.pid(), pid);
  EXPECT_EQ(first.pid(), -1);  // NOLINT(bugprone-use-after-move): the moved-from state is the point
  EXPECT_EQ(first.exit_status(), std::nullopt);
  Subprocess third(shell("exit 4"));
  third = std::move(second);  // the child third held is stopped and reaped
  EXPECT_EQ(third.pid(), pid);
  EXPECT_EQ(third.kill(), 128 + SIGKILL);
}

}  // namespace
}  // namespace showme::testing
