// The listener-driven subscription, in one process: it delivers every sample in order, keeps a callback's exceptions
// from Cyclone (logged, counted, the first one rethrown on the owner's thread), and its destruction waits for a
// callback in progress while samples arrive.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "showme/core/error.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/ping.hpp"
#include "showme/dds/subscription.hpp"
#include "showme/dds/topic_names.hpp"
#include "showme/dds/writer.hpp"

namespace showme::testing {
namespace {

// No other test uses this domain; tests of this file run at once in several processes, each on
// topics named after its test.
constexpr dds_domainid_t kDomain = 129;
constexpr std::chrono::seconds kTimeout{10};

using Subscription = dds::Subscription<dds::Ping>;
static_assert(!std::is_copy_constructible_v<Subscription> && !std::is_move_constructible_v<Subscription>,
              "the listener's argument is the subscription itself");

// A topic of the test's own; a Topic only views its name, which must outlive it.
std::string topic_name() {
  return "showme/v2/test/subscription/" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name());
}

template <class Predicate>
bool eventually(Predicate predicate) {
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  while (!predicate()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

dds::Ping ping(std::uint32_t counter, std::size_t payload_bytes = 0) {
  return dds::Ping{.stream = 1, .counter = counter, .payload = std::vector<std::uint8_t>(payload_bytes, 0x5a)};
}

TEST(SubscriptionTest, DeliversEverySampleInOrder) {
  constexpr std::uint32_t kCount = 2000;  // many batches of Subscription::kBatch
  const std::string name = topic_name();
  const dds::Topic<dds::Ping> topic{name, dds::QosProfile::kStream};
  const dds::Participant participant(kDomain);
  dds::Writer<dds::Ping> writer(participant, topic);

  std::mutex mutex;
  std::vector<dds::Ping> received;
  Subscription subscription(participant, topic, [&](dds::Ping&& sample) {
    const std::scoped_lock lock(mutex);
    received.push_back(std::move(sample));
  });
  ASSERT_TRUE(writer.wait_for_readers(1, kTimeout));

  for (std::uint32_t counter = 1; counter <= kCount; ++counter) writer.write(ping(counter, counter % 100));
  ASSERT_TRUE(eventually([&] { return subscription.delivered_samples() == kCount; }))
      << subscription.delivered_samples() << " of " << kCount << " delivered";

  const std::scoped_lock lock(mutex);
  ASSERT_EQ(received.size(), kCount);
  for (std::uint32_t counter = 1; counter <= kCount; ++counter) {
    ASSERT_EQ(received[counter - 1], ping(counter, counter % 100)) << "sample " << counter;
  }
  EXPECT_EQ(subscription.callback_errors(), 0u);
  EXPECT_EQ(subscription.dropped_samples(), 0u);
  EXPECT_NO_THROW(subscription.rethrow_callback_error());
}

TEST(SubscriptionTest, CatchesACallbacksExceptionsAndRethrowsTheFirst) {
  const std::string name = topic_name();
  const dds::Topic<dds::Ping> topic{name, dds::QosProfile::kStream};
  const dds::Participant participant(kDomain);
  dds::Writer<dds::Ping> writer(participant, topic);

  std::atomic<std::uint32_t> last{0};
  Subscription subscription(participant, topic, [&](dds::Ping&& sample) {
    last = sample.counter;
    if (sample.counter == 2) throw std::runtime_error("the second sample is refused");
    if (sample.counter == 4) throw InvalidInputError("the fourth sample is refused");
  });
  ASSERT_TRUE(writer.wait_for_readers(1, kTimeout));

  for (std::uint32_t counter = 1; counter <= 5; ++counter) writer.write(ping(counter));
  ASSERT_TRUE(eventually([&] { return subscription.delivered_samples() + subscription.callback_errors() == 5; }));
  EXPECT_EQ(last.load(), 5u) << "delivery stopped after an exception";
  EXPECT_EQ(subscription.delivered_samples(), 3u);
  EXPECT_EQ(subscription.callback_errors(), 2u);
  try {
    subscription.rethrow_callback_error();
    ADD_FAILURE() << "the callback's exception was not rethrown";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "the second sample is refused") << "not the first exception";
  }
  EXPECT_NO_THROW(subscription.rethrow_callback_error()) << "a rethrown exception is forgotten";

  writer.write(ping(6));
  ASSERT_TRUE(eventually([&] { return subscription.delivered_samples() == 4; }));
  EXPECT_NO_THROW(subscription.rethrow_callback_error());
}

TEST(SubscriptionTest, DestructionWhileSamplesArriveWaitsForTheCallback) {
  const std::string name = topic_name();
  const dds::Topic<dds::Ping> topic{name, dds::QosProfile::kLive};
  const dds::Participant participant(kDomain);
  dds::Writer<dds::Ping> writer(participant, topic);
  std::atomic<std::uint64_t> written{0};
  const std::jthread flood([&](const std::stop_token& stop) {
    for (std::uint32_t counter = 1; !stop.stop_requested(); ++counter) {
      writer.write(ping(counter, 256));
      ++written;
      if (counter % 16 == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });

  // Each round's callback works on state that dies right after the subscription: a callback that
  // ran or went on after the destructor would touch it.
  std::atomic<int> late_calls{0};
  std::uint64_t delivered = 0;
  for (int round = 0; round < 30; ++round) {
    struct State {
      std::atomic<bool> subscription_gone{false};
      std::atomic<bool> in_callback{false};
      std::vector<std::uint32_t> counters;
    };
    auto state = std::make_unique<State>();
    {
      const Subscription subscription(participant, topic, [&late_calls, &state = *state](dds::Ping&& sample) {
        state.in_callback = true;
        if (state.subscription_gone) ++late_calls;
        state.counters.push_back(sample.counter);
        std::this_thread::sleep_for(std::chrono::microseconds(300));  // so destruction meets a call
        state.in_callback = false;
      });
      (void)eventually([&] { return subscription.delivered_samples() > 0; });
      std::this_thread::sleep_for(std::chrono::milliseconds(round % 5));
    }
    EXPECT_FALSE(state->in_callback) << "the destructor returned while a callback ran";
    state->subscription_gone = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    delivered += state->counters.size();
    state.reset();
  }
  EXPECT_EQ(late_calls.load(), 0) << "a callback ran after its subscription was destroyed";
  EXPECT_GT(delivered, 0u);
  EXPECT_GT(written.load(), 0u);
}

}  // namespace
}  // namespace showme::testing
