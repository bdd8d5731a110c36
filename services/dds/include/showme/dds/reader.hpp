// A typed reader of one topic: takes the generated C samples (loaned, no copy of the buffers)
// and returns showme's C++ domain types. A sample that does not convert is dropped and counted.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <spdlog/spdlog.h>

#include "showme/dds/detail/loaned_samples.hpp"
#include "showme/dds/entity.hpp"
#include "showme/dds/error.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/qos.hpp"
#include "showme/dds/topic_names.hpp"
#include "showme/dds/topic_traits.hpp"
#include "showme/dds/waitset.hpp"
#include "showme/dds/writer.hpp"

namespace showme::dds {

template <class T>
class Reader {
 public:
  using Traits = TopicTraits<T>;
  // The most samples one take() hands out.
  static constexpr std::size_t kBatch = 64;

  Reader(const Participant& participant, const Topic<T>& topic)
      : topic_name_(topic.name),
        topic_(detail::create_topic(participant, Traits::descriptor(), topic.name)),
        reader_(dds_create_reader(participant.handle(), topic_.handle(), Qos(topic.profile).get(), nullptr),
                "create reader for " + topic_name_),
        read_condition_(dds_create_readcondition(reader_.handle(), DDS_ANY_STATE), "create read condition"),
        waitset_(participant) {
    waitset_.attach(read_condition_.handle());
  }

  // A sample and the writer it came from (its publication handle), for a reader that must know
  // whose command it runs.
  struct Received {
    T value;
    dds_instance_handle_t writer{0};
  };

  // Every sample received so far (up to kBatch per call), oldest first.
  [[nodiscard]] std::vector<T> take() {
    std::vector<T> values;
    for (auto& received : take_with_writers()) values.push_back(std::move(received.value));
    return values;
  }

  [[nodiscard]] std::vector<Received> take_with_writers() {
    return detail::take_converted<typename Traits::CType, kBatch>(
        reader_.handle(), "take from " + topic_name_,
        [](const typename Traits::CType& sample, const dds_sample_info_t& info) {
          Received received{T{}, info.publication_handle};
          from_c(sample, received.value);
          return received;
        },
        [this](const Error& error) {
          ++dropped_;
          spdlog::warn("dropped a sample on {}: {}", topic_name_, error.what());
        });
  }

  // Takes batches until the reader holds no more samples (a writer that keeps writing can keep
  // this going), oldest first.
  [[nodiscard]] std::vector<T> take_all() {
    std::vector<T> values;
    while (true) {
      auto batch = take();
      if (batch.empty()) return values;
      for (auto& value : batch) values.push_back(std::move(value));
    }
  }

  // The writers whose liveliness lapsed since the last call (the last one's handle when several
  // did at once), and how many are alive now. Only profiles with a lease (kCommand) lapse before
  // the participant's own lease ends.
  struct LivelinessChange {
    std::vector<dds_instance_handle_t> lost;
    std::uint32_t alive_writers{0};
  };
  [[nodiscard]] LivelinessChange take_liveliness_change() {
    dds_liveliness_changed_status_t status{};
    check(dds_get_liveliness_changed_status(reader_.handle(), &status), "liveliness of the writers of " + topic_name_);
    LivelinessChange change;
    change.alive_writers = status.alive_count;
    if (status.not_alive_count_change > 0 || status.alive_count_change < 0)
      change.lost.push_back(status.last_publication_handle);
    return change;
  }

  // Blocks until at least one sample is available or the timeout passes.
  [[nodiscard]] bool wait_for_data(std::chrono::nanoseconds timeout) { return waitset_.wait(timeout); }

  // Takes samples until `count` arrived or the timeout passes; returns what arrived.
  [[nodiscard]] std::vector<T> take_at_least(std::size_t count, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::vector<T> values;
    while (values.size() < count) {
      for (auto& value : take()) values.push_back(std::move(value));
      const auto now = std::chrono::steady_clock::now();
      if (values.size() >= count || now >= deadline) break;
      (void)wait_for_data(deadline - now);
    }
    return values;
  }

  [[nodiscard]] std::uint32_t matched_writers() const { return detail::subscription_matched_count(reader_.handle()); }

  [[nodiscard]] bool wait_for_writers(std::uint32_t at_least, std::chrono::milliseconds timeout) const {
    return detail::wait_until_count([this] { return matched_writers(); }, at_least, timeout);
  }

  [[nodiscard]] std::uint64_t dropped_samples() const noexcept { return dropped_.load(); }
  [[nodiscard]] dds_entity_t handle() const noexcept { return reader_.handle(); }

 private:
  std::string topic_name_;
  Entity topic_;
  Entity reader_;
  Entity read_condition_;
  WaitSet waitset_;
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace showme::dds
