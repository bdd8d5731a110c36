// Base of the tests that start DDS processes: loopback configuration, a private domain id per
// test, and a check that every process a test started is gone when it ends.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <list>
#include <optional>
#include <string>
#include <vector>

#include "child_process.hpp"

namespace showme::testing {

class DdsProcessTest : public ::testing::Test {
 protected:
  void SetUp() override { use_loopback_dds_configuration(); }

  void TearDown() override {
    peers_.clear();
    EXPECT_TRUE(child_processes_of_this_process().empty()) << "a process started by the test is still running";
  }

  ChildProcess& start_peer(const std::vector<std::string>& arguments) {
    peers_.emplace_back(SHOWME_DDS_TEST_PEER, arguments);
    return peers_.back();
  }

  std::list<ChildProcess> peers_;  // a list: tests hold references to its elements
};

inline constexpr std::chrono::seconds kPeerStartTimeout{20};

}  // namespace showme::testing
