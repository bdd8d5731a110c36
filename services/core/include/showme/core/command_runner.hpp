// A command run to completion with its stdout and stderr captured apart: the tests of a command's
// whole contract (exit status, what goes to which stream) and the benchmarks that time another
// program (the report's load in a browser).
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace showme {

struct CommandResult {
  // The exit code, or 128 + the signal number when a signal ended the child (as a shell reports it);
  // a child still running at the timeout is killed with SIGKILL, so it reports 128 + 9.
  int exit_status;
  std::string standard_output;
  std::string standard_error;
};

// Runs `executable` (a path; no PATH search) with `arguments`, stdin from /dev/null, and waits for it
// to exit. The child is always reaped, also on timeout, and dies with its parent (PR_SET_PDEATHSIG).
// A failed exec reports status 127. Throws Error when no child could be started.
[[nodiscard]] CommandResult run_command(const std::string& executable, const std::vector<std::string>& arguments,
                                        std::chrono::seconds timeout);

}  // namespace showme
