// The other process of the DDS tests. Modes:
//   echo DOMAIN                     republish every sample of every type from .../in to .../out
//   replier DOMAIN WORKERS          serve the planning service with a deterministic answer
//   requester DOMAIN CLIENT COUNT   make COUNT calls and check each reply answers its request
//   latched-writer DOMAIN           publish one TRANSIENT_LOCAL task plan, then stay alive
// It prints "ready" once its endpoints exist and runs until SIGTERM (requester: until done).
#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "peer_protocol.hpp"
#include "sample_values.hpp"
#include "showme/dds/planning_service.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/replier.hpp"
#include "showme/dds/requester.hpp"
#include "showme/dds/writer.hpp"

namespace {

std::atomic<bool> g_stop{false};

void ready() {
  fmt::print("ready\n");
  std::fflush(stdout);
}

void wait_for_stop() {
  while (!g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

template <class T>
std::function<void()> echo_of(showme::dds::Participant& participant, std::vector<std::shared_ptr<void>>& keep) {
  const showme::testing::EchoTopics<T> topics;
  auto reader = std::make_shared<showme::dds::Reader<T>>(participant, topics.in());
  auto writer = std::make_shared<showme::dds::Writer<T>>(participant, topics.out());
  keep.push_back(reader);
  keep.push_back(writer);
  return [reader, writer] {
    for (const auto& value : reader->take()) {
      // Discovery is not symmetric in time: the test may already see this writer while the writer
      // does not yet see the test's reader, and a volatile sample written then is lost.
      (void)writer->wait_for_readers(1, std::chrono::seconds(10));
      writer->write(value);
    }
  };
}

int run_echo(showme::dds::Participant& participant) {
  using namespace showme;
  std::vector<std::shared_ptr<void>> keep;
  std::vector<std::function<void()>> echoes{
      echo_of<FramePoses>(participant, keep),        echo_of<SceneGraph>(participant, keep),
      echo_of<Segmentation>(participant, keep),      echo_of<TaskPlan>(participant, keep),
      echo_of<TrajectoryCommand>(participant, keep), echo_of<TrajectoryResult>(participant, keep),
      echo_of<JointState>(participant, keep),        echo_of<GripperCommand>(participant, keep),
      echo_of<NodeStatus>(participant, keep),        echo_of<PlanRequest>(participant, keep),
      echo_of<PlanReply>(participant, keep)};
  ready();
  while (!g_stop) {
    for (auto& echo : echoes) echo();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return EXIT_SUCCESS;
}

int run_replier(showme::dds::Participant& participant, std::size_t workers) {
  showme::dds::Replier<showme::dds::PlanningService> replier(
      participant, showme::testing::answer_of,
      showme::dds::ReplierOptions{
          .service_name = "", .workers = workers, .reply_match_timeout = std::chrono::seconds(5)});
  ready();
  wait_for_stop();
  return EXIT_SUCCESS;
}

int run_requester(showme::dds::Participant& participant, int client, int count) {
  showme::dds::Requester<showme::dds::PlanningService> requester(participant);
  int matched = 0;
  for (int i = 0; i < count; ++i) {
    const auto request = showme::testing::request_of(client, i);
    const auto reply = requester.call(request, std::chrono::seconds(20));
    if (reply == showme::testing::answer_of(request)) {
      ++matched;
    } else {
      fmt::print("mismatch client {} call {}: got '{}'\n", client, i, reply.message);
    }
  }
  fmt::print("matched {} of {}\n", matched, count);
  return matched == count ? EXIT_SUCCESS : EXIT_FAILURE;
}

int run_latched_writer(showme::dds::Participant& participant) {
  showme::dds::Writer<showme::TaskPlan> writer(participant, showme::testing::kLatchedPlans);
  writer.write(showme::testing::sample_task_plan());
  fmt::print("written\n");
  std::fflush(stdout);
  wait_for_stop();
  return EXIT_SUCCESS;
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGTERM, [](int) { g_stop = true; });
  std::signal(SIGINT, [](int) { g_stop = true; });
  if (argc < 3) {
    fmt::print(stderr, "usage: dds_test_peer MODE DOMAIN [ARGS]\n");
    return 2;
  }
  const std::string mode = argv[1];
  try {
    showme::dds::Participant participant(static_cast<dds_domainid_t>(std::atoi(argv[2])));
    if (mode == "echo") return run_echo(participant);
    if (mode == "replier" && argc == 4) return run_replier(participant, static_cast<std::size_t>(std::atoi(argv[3])));
    if (mode == "requester" && argc == 5) return run_requester(participant, std::atoi(argv[3]), std::atoi(argv[4]));
    if (mode == "latched-writer") return run_latched_writer(participant);
  } catch (const std::exception& error) {
    fmt::print("error: {}\n", error.what());
    return EXIT_FAILURE;
  }
  fmt::print(stderr, "dds_test_peer: unknown mode or arguments\n");
  return 2;
}
