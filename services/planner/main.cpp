// showme-planner: the planner service. Answers PlanRequests on DDS request/reply
// (showme/v1/planner/request and .../reply) with collision-free, time-parameterized Panda
// trajectories from showme_planner, one planning context per request, several requests at once.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "showme/core/error.hpp"
#include "showme/core/program_command_line.hpp"
#include "showme/core/program_main.hpp"
#include "showme/core/shutdown_signal.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/planning_service.hpp"
#include "showme/dds/replier.hpp"
#include "showme/planner/planning_context.hpp"
#include "showme/planner/robot_model.hpp"

namespace showme {
namespace {

struct ServiceOptions {
  int domain_id{-1};
  std::string service_name{"planner"};
  int workers{2};
  std::string urdf;
  std::string base_link{"panda_link0"};
  std::string tip_link{"panda_hand_tcp"};
  std::string limits;
};

int run(const ServiceOptions& options) {
  // The robot and its self-collision model, built once and shared (read-only) by every worker.
  const planner::PlanningContext context(options.urdf.empty() ? planner::RobotModel::panda()
                                                              : planner::RobotModel(options.urdf, options.base_link,
                                                                                    options.tip_link, options.limits));
  const auto domain =
      options.domain_id >= 0 ? static_cast<dds_domainid_t>(options.domain_id) : dds::domain_id_from_environment(0);
  dds::Participant participant(domain);
  const ShutdownSignal shutdown;
  dds::Replier<dds::PlanningService> replier(
      participant,
      [&context](const PlanRequest& request) {
        const auto reply = planner::plan_request(context, request);
        spdlog::info("request ({} goal, {}): {}{}", request.goal_kind == GoalKind::kJoints ? "joint" : "pose", request.planner,
                     reply.status == PlanStatus::kSuccess ? "success, " : "refused: ", reply.message);
        return reply;
      },
      dds::ReplierOptions{.service_name = options.service_name,
                          .workers = static_cast<std::size_t>(options.workers),
                          .reply_match_timeout = std::chrono::milliseconds(2000)});
  fmt::print("showme-planner: serving '{}' on domain {} with {} workers ({} joints)\n", options.service_name, domain,
             options.workers, context.model().dof());
  std::fflush(stdout);
  while (!shutdown.requested()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  fmt::print("showme-planner: stopped by a signal\n");
  return EXIT_SUCCESS;
}

}  // namespace
}  // namespace showme

int main(int argc, char** argv) {
  CLI::App app{"showme-planner: collision-free Panda trajectories over DDS request/reply"};
  showme::ServiceOptions options;
  app.add_option("--domain", options.domain_id, "DDS domain id (default: SHOWME_DOMAIN_ID or 0)")->check(CLI::Range(0, 232));
  app.add_option("--service", options.service_name, "Service name (topics showme/v1/<name>/request, .../reply)")
      ->capture_default_str();
  app.add_option("--workers", options.workers, "Requests planned at once")->check(CLI::Range(1, 64))->capture_default_str();
  auto* urdf = app.add_option("--urdf", options.urdf, "Another arm's URDF (default: the project's Panda)")->check(CLI::ExistingFile);
  app.add_option("--base-link", options.base_link, "With --urdf: the chain's base link")->needs(urdf)->capture_default_str();
  app.add_option("--tip-link", options.tip_link, "With --urdf: the chain's tip link")->needs(urdf)->capture_default_str();
  app.add_option("--limits", options.limits, "With --urdf: acceleration limits YAML")->needs(urdf)->check(CLI::ExistingFile);
  bool verbose = false;
  showme::add_program_options(app, "showme-planner", verbose);
  CLI11_PARSE(app, argc, argv);
  return showme::run_program("showme-planner", verbose, [&options] { return showme::run(options); });
}
