// Discovery as `showme topics` uses it, in one process on a domain of its own (107): a typed
// writer and reader appear under their topic and type with their counts, another prefix hides
// them, and a writer deleted is counted no more.
#include <gtest/gtest.h>

#include <chrono>
#include <optional>
#include <thread>
#include <vector>

#include "showme/dds/discovery.hpp"
#include "showme/dds/reader.hpp"
#include "showme/dds/writer.hpp"

namespace showme::dds {
namespace {

using namespace std::chrono_literals;

constexpr dds_domainid_t kDomain = 107;
constexpr Topic<SceneGraph> kTopic{"showme/v2/discovery_test/scene_graphs", QosProfile::kStream};

// The topic's entry once it has the counts wanted, or what discovery last said after 5 s.
std::optional<DiscoveredTopic> wait_for(Discovery& discovery, std::size_t writers, std::size_t readers) {
  std::optional<DiscoveredTopic> last;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (std::chrono::steady_clock::now() < deadline) {
    last.reset();
    for (const auto& topic : discovery.topics("showme/v2/discovery_test/")) {
      if (topic.name == kTopic.name) last = topic;
    }
    if (last && last->writers == writers && last->readers == readers) return last;
    if (!last && writers == 0 && readers == 0) return last;
    std::this_thread::sleep_for(20ms);
  }
  return last;
}

TEST(Discovery, CountsTheWritersAndReadersOfATopic) {
  const Participant participant(kDomain);
  Discovery discovery(participant);
  const Reader<SceneGraph> reader(participant, kTopic);
  std::optional<Writer<SceneGraph>> writer;
  writer.emplace(participant, kTopic);
  const Writer<SceneGraph> second(participant, kTopic);

  const auto seen = wait_for(discovery, 2, 1);
  ASSERT_TRUE(seen);
  EXPECT_EQ(seen->type, "showme::v2::SceneGraph");
  EXPECT_EQ(seen->writers, 2U);
  EXPECT_EQ(seen->readers, 1U);
  EXPECT_TRUE(discovery.topics("showme/v3/").empty());

  writer.reset();
  const auto after = wait_for(discovery, 1, 1);
  ASSERT_TRUE(after);
  EXPECT_EQ(after->writers, 1U);
}

}  // namespace
}  // namespace showme::dds
