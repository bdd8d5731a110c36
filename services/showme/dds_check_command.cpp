// `showme dds-check`: proves that this machine's DDS set-up works — a participant is created
// with the configured CYCLONEDDS_URI, a sample goes through a writer and reader, and a request
// is answered by a replier — all in this one process, on private topic names.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdlib>
#include <string>

#include "commands.hpp"
#include "showme/dds/domain_option.hpp"
#include "showme/dds/planning_service.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/replier.hpp"
#include "showme/dds/requester.hpp"
#include "showme/dds/writer.hpp"

namespace showme::cli {
namespace {

struct DdsCheckOptions {
  int domain_id{dds::kDomainFromEnvironment};
  double timeout_s{5.0};
};

int run_dds_check(const DdsCheckOptions& options) {
  using namespace std::chrono;
  const char* uri = std::getenv("CYCLONEDDS_URI");
  const auto domain = dds::domain_of(options.domain_id);
  fmt::print("DDS check: domain {}, CYCLONEDDS_URI={}\n", domain, uri != nullptr ? uri : "(unset: Cyclone's default)");
  const auto timeout = duration_cast<milliseconds>(duration<double>(options.timeout_s));
  const auto start = steady_clock::now();

  dds::Participant participant(domain);
  constexpr dds::Topic<FramePoses> kCheckPoses{"showme/v2/dds_check/element_poses", dds::QosProfile::kStream};
  dds::Writer<FramePoses> writer(participant, kCheckPoses);
  dds::Reader<FramePoses> reader(participant, kCheckPoses);
  if (!writer.wait_for_readers(1, timeout)) throw TimeoutError("DDS check: the writer matched no reader");
  FramePoses sent{.demonstration = "dds-check", .frame = 1, .time_s = 0.0, .end_of_stream = true, .elements = {}};
  sent.elements.push_back({.name = "hand", .pose = Pose{}});
  writer.write(sent);
  const auto received = reader.take_at_least(1, timeout);
  if (received.size() != 1 || received.front() != sent) throw Error("DDS check: the sample did not come back intact");
  fmt::print("  publish/subscribe: ok ({} ms)\n", duration_cast<milliseconds>(steady_clock::now() - start).count());

  const auto rpc_start = steady_clock::now();
  dds::Replier<dds::PlanningService> replier(
      participant,
      [](const PlanRequest& request) {
        PlanReply reply;
        reply.status = PlanStatus::kInvalidRequest;
        reply.message = fmt::format("dds-check echo of {} start positions", request.start_positions.size());
        return reply;
      },
      dds::ReplierOptions{.service_name = "dds_check_planner", .workers = 1, .reply_match_timeout = timeout});
  dds::Requester<dds::PlanningService> requester(participant, "dds_check_planner");
  PlanRequest request;
  request.start_positions = {0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785};
  const PlanReply reply = requester.call(request, timeout);
  if (reply.message != "dds-check echo of 7 start positions")
    throw Error("DDS check: the reply did not match the request");
  fmt::print("  request/reply: ok ({} ms)\n", duration_cast<milliseconds>(steady_clock::now() - rpc_start).count());
  fmt::print("DDS check passed\n");
  return EXIT_SUCCESS;
}

}  // namespace

void add_dds_check_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<DdsCheckOptions>();
  CLI::App* command =
      app.add_subcommand("dds-check", "Check that DDS works here: pub/sub and request/reply in one process");
  dds::add_domain_option(*command, options->domain_id);
  command->add_option("--timeout", options->timeout_s, "Seconds each step may take")->check(CLI::PositiveNumber);
  // The name it had when it took milliseconds: still taken, not shown.
  command
      ->add_option_function<double>(
          "--timeout-ms", [options](double milliseconds) { options->timeout_s = milliseconds / 1000.0; },
          "Deprecated: --timeout in seconds")
      ->group("");
  command->callback([&action, options] { action = [options] { return run_dds_check(*options); }; });
}

}  // namespace showme::cli
