// A typed writer of one topic: takes showme's C++ domain type and publishes the generated C
// sample, so no service touches the C structs.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

#include "showme/dds/detail/owned_sample.hpp"
#include "showme/dds/entity.hpp"
#include "showme/dds/error.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/qos.hpp"
#include "showme/dds/topic_names.hpp"
#include "showme/dds/topic_traits.hpp"

namespace showme::dds {

namespace detail {
Entity create_topic(const Participant& participant, const dds_topic_descriptor_t* descriptor, std::string_view name);
std::uint32_t publication_matched_count(dds_entity_t writer);
std::uint32_t subscription_matched_count(dds_entity_t reader);
// Polls `count` until it reaches `at_least` or the timeout passes; true when reached.
template <class Count>
bool wait_until_count(Count count, std::uint32_t at_least, std::chrono::milliseconds timeout);
}  // namespace detail

template <class T>
class Writer {
 public:
  using Traits = TopicTraits<T>;

  Writer(const Participant& participant, const Topic<T>& topic)
      : topic_name_(topic.name),
        topic_(detail::create_topic(participant, Traits::descriptor(), topic.name)),
        writer_(dds_create_writer(participant.handle(), topic_.handle(), Qos(topic.profile).get(), nullptr),
                "create writer for " + topic_name_) {}

  void write(const T& value) {
    detail::OwnedSample<typename Traits::CType> sample(Traits::descriptor());
    to_c(value, sample.get());
    check(dds_write(writer_.handle(), &sample.get()), "write to " + topic_name_);
  }

  // Unregisters and disposes the instance of `value`'s key (a latched sample late joiners no longer get).
  void dispose(const T& value) {
    detail::OwnedSample<typename Traits::CType> sample(Traits::descriptor());
    to_c(value, sample.get());
    check(dds_writedispose(writer_.handle(), &sample.get()), "dispose on " + topic_name_);
  }

  // Unregisters the instance of `value`'s key: this writer writes no more of it (a stream that
  // ended), so readers may forget the instance once they took its samples, as they do when a
  // writer goes away. A long-lived writer of many keys otherwise keeps every one alive in them.
  void unregister(const T& value) {
    detail::OwnedSample<typename Traits::CType> sample(Traits::descriptor());
    to_c(value, sample.get());
    check(dds_unregister_instance(writer_.handle(), &sample.get()), "unregister on " + topic_name_);
  }

  [[nodiscard]] std::uint32_t matched_readers() const { return detail::publication_matched_count(writer_.handle()); }

  [[nodiscard]] bool wait_for_readers(std::uint32_t at_least, std::chrono::milliseconds timeout) const {
    return detail::wait_until_count([this] { return matched_readers(); }, at_least, timeout);
  }

  // Blocks until every matched reliable reader acknowledged all samples written so far, so a
  // process may exit without losing its last samples; false when the timeout passed first.
  [[nodiscard]] bool wait_for_acknowledgments(std::chrono::milliseconds timeout) const {
    try {
      check(dds_wait_for_acks(writer_.handle(), std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count()),
            "wait for acknowledgments on " + topic_name_);
      return true;
    } catch (const TimeoutError&) {
      return false;
    }
  }
  [[nodiscard]] dds_entity_t handle() const noexcept { return writer_.handle(); }
  [[nodiscard]] const std::string& topic_name() const noexcept { return topic_name_; }

 private:
  std::string topic_name_;
  Entity topic_;
  Entity writer_;
};

}  // namespace showme::dds

#include "showme/dds/detail/wait_until_count.hpp"
