// A listener-driven subscription to one topic: Cyclone calls it on the thread that delivers the
// samples as soon as they arrive, and it hands each converted sample to the user's callback there,
// with no wake-up of an application thread (rclcpp's subscription callbacks, cyclonedds-cxx's
// DataReaderListener). For a handler that answers at once (a reply, a relay); a handler that works
// long or blocks holds up Cyclone's receive thread, and belongs behind a dds::Reader instead.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include <spdlog/spdlog.h>

#include "showme/core/error.hpp"
#include "showme/dds/detail/loaned_samples.hpp"
#include "showme/dds/entity.hpp"
#include "showme/dds/error.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/qos.hpp"
#include "showme/dds/topic_names.hpp"
#include "showme/dds/topic_traits.hpp"
#include "showme/dds/writer.hpp"

namespace showme::dds {

// The contract of the callback:
// - it runs on the thread that delivers the samples: Cyclone's receive thread for a writer in
//   another process, the writing thread itself for one in this process. One call at a time, in
//   the order the samples arrived (per writer and key, as a Reader takes them). It must not
//   destroy its Subscription (Cyclone's delete waits for the call in progress: for itself);
// - an exception it throws does not reach Cyclone: it is logged, counted (callback_errors()), and
//   the first one is kept for rethrow_callback_error() on the owner's thread; delivery goes on
//   with the next sample. A take that Cyclone refuses is handled the same way;
// - a sample that does not convert (showme::Error from the conversion) is dropped and counted
//   (dropped_samples()), as a Reader drops it; the callback never sees it.
// Destruction deletes the reader first: no call starts after that, and one in progress ends
// before the destructor returns. What the callback uses must outlive the Subscription (declare it
// before the Subscription).
template <class T>
class Subscription {
 public:
  using Traits = TopicTraits<T>;
  using Callback = std::function<void(T&&)>;
  // The most samples one take hands out; a call takes batches until the reader is empty.
  static constexpr std::size_t kBatch = 64;

  // The callback may be called before the constructor returns (a latched sample, a writer that
  // is already writing). Throws DdsError when Cyclone refuses the topic or the reader.
  Subscription(const Participant& participant, const Topic<T>& topic, Callback callback)
      : topic_name_(topic.name),
        take_operation_("take from " + topic_name_),
        callback_(std::move(callback)),
        topic_(detail::create_topic(participant, Traits::descriptor(), topic.name)),
        reader_(create_reader(participant, topic.profile)) {}

  // The listener's argument is this object: it neither moves nor copies.
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;
  Subscription(Subscription&&) = delete;
  Subscription& operator=(Subscription&&) = delete;
  ~Subscription() = default;

  // Rethrows, on the calling thread, the first exception a callback threw since the last call, and
  // forgets it; returns when none did. Thread safe.
  void rethrow_callback_error() {
    std::exception_ptr error;
    {
      const std::scoped_lock lock(error_mutex_);
      error = std::exchange(first_error_, nullptr);
    }
    if (error) std::rethrow_exception(error);
  }

  // Samples the callback returned from, calls that threw (or takes that failed), samples that did
  // not convert. Thread safe.
  [[nodiscard]] std::uint64_t delivered_samples() const noexcept { return delivered_.load(); }
  [[nodiscard]] std::uint64_t callback_errors() const noexcept { return callback_errors_.load(); }
  [[nodiscard]] std::uint64_t dropped_samples() const noexcept { return dropped_.load(); }

  [[nodiscard]] std::uint32_t matched_writers() const { return detail::subscription_matched_count(reader_.handle()); }
  [[nodiscard]] bool wait_for_writers(std::uint32_t at_least, std::chrono::milliseconds timeout) const {
    return detail::wait_until_count([this] { return matched_writers(); }, at_least, timeout);
  }
  [[nodiscard]] dds_entity_t handle() const noexcept { return reader_.handle(); }

 private:
  using CType = typename Traits::CType;
  using Batch = detail::LoanedSamples<CType, kBatch>;

  // The listener is passed at creation, so no sample arrives before it is there; Cyclone copies
  // it, so it is deleted here.
  Entity create_reader(const Participant& participant, QosProfile profile) {
    const std::unique_ptr<dds_listener_t, decltype(&dds_delete_listener)> listener(dds_create_listener(this),
                                                                                   &dds_delete_listener);
    if (!listener) throw DdsError("create a listener for " + topic_name_, DDS_RETCODE_OUT_OF_RESOURCES);
    dds_lset_data_available(listener.get(), &Subscription::on_data_available);
    return Entity(dds_create_reader(participant.handle(), topic_.handle(), Qos(profile).get(), listener.get()),
                  "create reader for " + topic_name_);
  }

  static void on_data_available(dds_entity_t reader, void* self) noexcept {
    static_cast<Subscription*>(self)->deliver(reader);
  }

  // Takes until the reader is empty: Cyclone calls again only when more samples arrive, so a
  // sample left behind would wait for the next one. Each batch's loan goes back before the
  // callbacks run.
  void deliver(dds_entity_t reader) noexcept {
    try {
      for (;;) {
        auto batch = Batch::take(reader, take_operation_);
        if (batch.empty()) return;
        auto values = detail::convert_samples(
            std::move(batch),
            [](const CType& sample, const dds_sample_info_t&) {
              T value{};
              from_c(sample, value);
              return value;
            },
            [this](const Error& error) {
              ++dropped_;
              spdlog::warn("dropped a sample on {}: {}", topic_name_, error.what());
            });
        for (auto& value : values) invoke(std::move(value));
      }
    } catch (...) {
      // A take Cyclone refused, or memory that ran out: nothing was delivered from this batch.
      record(std::current_exception());
    }
  }

  void invoke(T&& value) noexcept {
    try {
      callback_(std::move(value));
      ++delivered_;
    } catch (...) {
      record(std::current_exception());
    }
  }

  void record(std::exception_ptr error) noexcept {
    ++callback_errors_;
    try {
      std::rethrow_exception(error);
    } catch (const std::exception& exception) {
      spdlog::error("the subscription to {} caught: {}", topic_name_, exception.what());
    } catch (...) {
      spdlog::error("the subscription to {} caught an exception that is no std::exception", topic_name_);
    }
    const std::scoped_lock lock(error_mutex_);
    if (!first_error_) first_error_ = std::move(error);
  }

  // Everything the listener uses comes before reader_, the last member: it is ready before the
  // first call and deleted after the last.
  std::string topic_name_;
  std::string take_operation_;
  Callback callback_;
  std::atomic<std::uint64_t> delivered_{0};
  std::atomic<std::uint64_t> callback_errors_{0};
  std::atomic<std::uint64_t> dropped_{0};
  std::mutex error_mutex_;
  std::exception_ptr first_error_;
  Entity topic_;
  Entity reader_;
};

}  // namespace showme::dds
