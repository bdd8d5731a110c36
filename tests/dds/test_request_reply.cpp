// Request/reply and latched state across processes.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "dds_process_test.hpp"
#include "peer_protocol.hpp"
#include "sample_values.hpp"
#include "showme/dds/planning_service.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/replier.hpp"
#include "showme/dds/requester.hpp"

namespace showme::testing {
namespace {

using namespace std::chrono_literals;

class RequestReplyTest : public DdsProcessTest {};

TEST_F(RequestReplyTest, EightClientProcessesEachGetExactlyTheirHundredReplies) {
  constexpr dds_domainid_t kDomain = 121;
  constexpr int kClients = 8;
  constexpr int kCalls = 100;
  ASSERT_TRUE(start_peer({"replier", std::to_string(kDomain), "4"}).wait_for_line("ready", kPeerStartTimeout));
  std::vector<ChildProcess*> clients;
  for (int client = 0; client < kClients; ++client) {
    clients.push_back(
        &start_peer({"requester", std::to_string(kDomain), std::to_string(client), std::to_string(kCalls)}));
  }
  for (int client = 0; client < kClients; ++client) {
    const auto status = clients[static_cast<std::size_t>(client)]->wait_for_exit(120s);
    ASSERT_TRUE(status.has_value()) << "client " << client << " did not finish";
    std::string output;
    while (const auto line = clients[static_cast<std::size_t>(client)]->read_line(100ms)) output += *line + "\n";
    EXPECT_EQ(*status, 0) << "client " << client << ":\n" << output;
    EXPECT_NE(output.find("matched 100 of 100"), std::string::npos) << "client " << client << ":\n" << output;
  }
}

TEST_F(RequestReplyTest, CallWithoutReplierTimesOutWithinItsDeadline) {
  constexpr dds_domainid_t kDomain = 122;
  dds::Participant participant(kDomain);
  dds::Requester<dds::PlanningService> requester(participant);
  const auto start = std::chrono::steady_clock::now();
  try {
    (void)requester.call(request_of(0, 0), 300ms);
    FAIL() << "a call with no replier returned";
  } catch (const TimeoutError& error) {
    EXPECT_NE(std::string(error.what()).find("no 'planner' service matched within 300 ms"), std::string::npos)
        << error.what();
  }
  const auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_GE(elapsed, 300ms);
  EXPECT_LT(elapsed, 300ms + 2s) << "the deadline was not kept";
}

TEST_F(RequestReplyTest, HandlerRefusingARequestGivesARemoteErrorAndTheServiceGoesOn) {
  constexpr dds_domainid_t kDomain = 123;
  dds::Participant participant(kDomain);
  dds::Replier<dds::PlanningService> replier(participant, [](const PlanRequest& request) {
    if (request.start_positions.empty()) throw InvalidInputError("no start state");
    return answer_of(request);
  });
  dds::Requester<dds::PlanningService> requester(participant);
  EXPECT_THROW((void)requester.call(PlanRequest{}, 5s), dds::RemoteError);
  EXPECT_EQ(requester.call(request_of(3, 4), 5s), answer_of(request_of(3, 4)));
  EXPECT_EQ(replier.served(), 2u);
}

TEST_F(RequestReplyTest, ThreadsOfOneRequesterGetTheirOwnReplies) {
  constexpr dds_domainid_t kDomain = 124;
  ASSERT_TRUE(start_peer({"replier", std::to_string(kDomain), "2"}).wait_for_line("ready", kPeerStartTimeout));
  dds::Participant participant(kDomain);
  dds::Requester<dds::PlanningService> requester(participant);
  std::vector<std::thread> threads;
  std::atomic<int> matched{0};
  for (int thread = 0; thread < 4; ++thread) {
    threads.emplace_back([&, thread] {
      for (int call = 0; call < 25; ++call) {
        if (requester.call(request_of(thread, call), 20s) == answer_of(request_of(thread, call))) ++matched;
      }
    });
  }
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(matched.load(), 100);
}

TEST_F(RequestReplyTest, LatchedSampleReachesAReaderThatJoinsLate) {
  constexpr dds_domainid_t kDomain = 125;
  ASSERT_TRUE(start_peer({"latched-writer", std::to_string(kDomain)}).wait_for_line("written", kPeerStartTimeout));
  dds::Participant participant(kDomain);
  dds::Reader<TaskPlan> reader(participant, kLatchedPlans);
  const auto received = reader.take_at_least(1, 10s);
  ASSERT_EQ(received.size(), 1u);
  EXPECT_EQ(received.front(), sample_task_plan());
}

}  // namespace
}  // namespace showme::testing
