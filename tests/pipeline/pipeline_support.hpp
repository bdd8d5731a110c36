// The pipeline's services as processes of a test: how each is started on a domain (directly, or
// under a prefix such as `ip netns exec NS`), its ready line awaited, and what a successful replica
// of the bundled demonstration must show — judged on what the test's own participant (or the
// pipeline_checker helper) received, and on the executive's report.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <filesystem>
#include <list>
#include <string>
#include <string_view>
#include <vector>

#include "child_process.hpp"
#include "pipeline_observer.hpp"
#include "temporary_directory.hpp"

namespace showme::testing {

inline constexpr const char* kDemonstration = "cups_on_tray";
inline constexpr const char* kWorld = "replica";
inline const std::filesystem::path kExamples = std::filesystem::path(SHOWME_SOURCE_DIR) / "examples" / "cups_on_tray";

// A bound on every wait, so that a broken pipeline fails instead of hanging; nothing is asserted
// about how long anything takes.
inline constexpr std::chrono::seconds kDeadline{300};

// The services a test started; every one is stopped (SIGTERM, then SIGKILL) when the set goes.
class ServiceSet {
 public:
  // Runs `binary` with `arguments`, after `prefix` when it is not empty (the prefix's first word
  // is the executable then).
  ChildProcess& start(const std::vector<std::string>& prefix, const std::string& binary,
                      const std::vector<std::string>& arguments);
  void clear() { children_.clear(); }

 private:
  std::list<ChildProcess> children_;  // a list: tests hold references to its elements
};

// Reads the child's lines until one starts with `prefix`; false on timeout or end of output.
[[nodiscard]] bool wait_for_line_starting(ChildProcess& child, std::string_view prefix,
                                          std::chrono::milliseconds timeout);

// Each service's command line on `domain` and the start of the line it prints when it is ready.
struct ServiceCommand {
  std::string binary;
  std::vector<std::string> arguments;
  std::string ready;
};
[[nodiscard]] ServiceCommand planner_command(dds_domainid_t domain, std::vector<std::string> extra = {});
[[nodiscard]] ServiceCommand controller_command(dds_domainid_t domain, const std::string& workcell);
[[nodiscard]] ServiceCommand analysis_command(dds_domainid_t domain, const std::filesystem::path& state_dir);
// Without `plan`, the executive waits for the plan on the topic.
[[nodiscard]] ServiceCommand executive_command(dds_domainid_t domain, const std::string& workcell,
                                               const std::filesystem::path& report,
                                               const std::filesystem::path& plan = {});
// Replays the bundled video once `subscribers` readers of element_poses matched.
[[nodiscard]] ServiceCommand perception_command(dds_domainid_t domain, int subscribers);

// Starts `command` and waits for its ready line (a failure of the test when it does not come).
ChildProcess& start_ready(ServiceSet& services, const ServiceCommand& command,
                          const std::vector<std::string>& prefix = {});

// The replica's acceptance (tests/executive/test_replica.cpp's, across processes): every node's last
// status is success, cup 1 released before cup 2 is reached, scene graphs published, and the last
// world frame puts each cup on the tray at the plan's relative pose within 1 cm and 5 degrees of yaw.
void expect_replica_succeeded(const PipelineObservation& observation, const std::string& label);

// The executive's --report: succeeded, and every node with it.
void expect_report_succeeded(const std::filesystem::path& report);

// Wall time since `start`, printed for the record (never asserted).
void print_wall_time(const std::string& label, std::chrono::steady_clock::time_point start);

}  // namespace showme::testing
