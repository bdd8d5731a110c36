// DDS timeouts become showme's TimeoutError: in dds::check, the one place where Cyclone's codes
// become exceptions, for a write no reader acknowledges in time, and for a reply that comes late.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "dds_process_test.hpp"
#include "peer_protocol.hpp"
#include "showme/core/error.hpp"
#include "showme/dds/error.hpp"
#include "showme/dds/planning_service.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/replier.hpp"
#include "showme/dds/requester.hpp"
#include "showme/dds/writer.hpp"

namespace showme::testing {
namespace {

using namespace std::chrono_literals;

// Domains no other test uses.
constexpr dds_domainid_t kSlowReplyDomain = 126;
constexpr dds_domainid_t kUnacknowledgedDomain = 128;

// Whether every thread of `pid` is stopped (state T in /proc/PID/task/TID/stat). kill(SIGSTOP)
// returns before the signal has stopped them all, and a thread not yet stopped still acknowledges.
bool all_threads_stopped(pid_t pid) {
  std::error_code error;
  for (const auto& task : std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/task", error)) {
    std::ifstream stat(task.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const auto name_end = line.rfind(')');  // the command name may hold spaces and parentheses
    if (name_end == std::string::npos || name_end + 2 >= line.size() || line[name_end + 2] != 'T') return false;
  }
  return !error;
}

TEST(Check, MapsATimeoutToTimeoutError) {
  try {
    (void)dds::check(DDS_RETCODE_TIMEOUT, "wait for acknowledgments on x");
    FAIL() << "a timeout passed";
  } catch (const dds::DdsError& error) {
    FAIL() << "a timeout became a DdsError: " << error.what();
  } catch (const TimeoutError& error) {
    EXPECT_EQ(std::string(error.what()),
              std::string("DDS: wait for acknowledgments on x failed: ") + dds_strretcode(DDS_RETCODE_TIMEOUT));
  }
}

TEST(Check, KeepsOtherCodesInADdsErrorAndPassesResults) {
  try {
    (void)dds::check(DDS_RETCODE_BAD_PARAMETER, "create topic");
    FAIL() << "an error passed";
  } catch (const dds::DdsError& error) {
    EXPECT_EQ(error.code(), DDS_RETCODE_BAD_PARAMETER);
  }
  EXPECT_EQ(dds::check(3, "take"), 3);
  EXPECT_EQ(dds::check(DDS_RETCODE_OK, "write"), DDS_RETCODE_OK);
}

class TimeoutTest : public DdsProcessTest {};

// A reader whose process is stopped acknowledges nothing, so Cyclone's wait for acknowledgments
// times out: the writer says so, and goes on once the reader is back.
TEST_F(TimeoutTest, AWriteNoReaderAcknowledgesTimesOut) {
  ChildProcess& peer = start_peer({"echo", std::to_string(kUnacknowledgedDomain)});
  ASSERT_TRUE(peer.wait_for_line("ready", kPeerStartTimeout));
  dds::Participant participant(kUnacknowledgedDomain);
  const EchoTopics<JointState> topics;
  dds::Writer<JointState> writer(participant, topics.in());
  dds::Reader<JointState> echoes(participant, topics.out());  // so that the peer's echo finds a reader
  ASSERT_TRUE(writer.wait_for_readers(1, 10s)) << "the peer's reader did not match";
  ASSERT_EQ(::kill(peer.pid(), SIGSTOP), 0);
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!all_threads_stopped(peer.pid()) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(1ms);
  }
  ASSERT_TRUE(all_threads_stopped(peer.pid())) << "the peer did not stop";
  writer.write(JointState{
      .robot = "panda", .time_s = 1.0, .names = {}, .positions = {}, .velocities = {}, .gripper_width = 0.0});
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(writer.wait_for_acknowledgments(300ms)) << "a stopped reader acknowledged";
  EXPECT_GE(std::chrono::steady_clock::now() - start, 300ms);
  EXPECT_THROW((void)dds::check(dds_wait_for_acks(writer.handle(), DDS_MSECS(100)), "wait for acknowledgments"),
               TimeoutError);
  ASSERT_EQ(::kill(peer.pid(), SIGCONT), 0);
  EXPECT_TRUE(writer.wait_for_acknowledgments(10s)) << "the reader back did not acknowledge";
}

TEST_F(TimeoutTest, AReplyThatComesLateIsATimeoutError) {
  dds::Participant participant(kSlowReplyDomain);
  dds::Replier<dds::PlanningService> replier(
      participant,
      [](const PlanRequest& request) {
        std::this_thread::sleep_for(1s);
        return answer_of(request);
      },
      dds::ReplierOptions{.service_name = "slow_planner", .workers = 1, .reply_match_timeout = 100ms});
  dds::Requester<dds::PlanningService> requester(participant, "slow_planner");
  ASSERT_TRUE(requester.wait_for_service(10s));
  const auto start = std::chrono::steady_clock::now();
  try {
    (void)requester.call(request_of(0, 0), 200ms);
    FAIL() << "a call answered after 1 s returned within 200 ms";
  } catch (const TimeoutError& error) {
    EXPECT_NE(std::string(error.what()).find("no reply from the 'slow_planner' service within 200 ms"),
              std::string::npos)
        << error.what();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, 200ms + 700ms) << "the call did not keep its deadline";
}

}  // namespace
}  // namespace showme::testing
