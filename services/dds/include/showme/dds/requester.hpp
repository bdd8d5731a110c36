// The client side of a DDS request/reply service (DDS-RPC basic mapping): call() sends one
// request and returns the reply to that request, or throws TimeoutError when no service matched
// or no reply came before the deadline. Safe to call from several threads at once.
#pragma once

#include <chrono>
#include <cstring>
#include <exception>
#include <future>
#include <mutex>
#include <stop_token>
#include <string>
#include <thread>
#include <unordered_map>
#include <variant>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "showme/dds/detail/c_sequence.hpp"
#include "showme/dds/detail/loaned_samples.hpp"
#include "showme/dds/detail/owned_sample.hpp"
#include "showme/dds/detail/rpc_support.hpp"
#include "showme/dds/qos.hpp"
#include "showme/dds/topic_names.hpp"
#include "showme/dds/waitset.hpp"
#include "showme/dds/writer.hpp"

namespace showme::dds {

template <class Service>
class Requester {
 public:
  using Request = typename Service::Request;
  using Reply = typename Service::Reply;

  explicit Requester(const Participant& participant, std::string service_name = std::string(Service::kDefaultName))
      : service_name_(std::move(service_name)),
        topics_(service_name_),
        request_topic_(detail::create_topic(participant, Service::request_descriptor(), topics_.request().name)),
        request_writer_(dds_create_writer(participant.handle(), request_topic_.handle(),
                                          Qos(topics_.request().profile).get(), nullptr),
                        "create request writer of " + service_name_),
        guid_(detail::entity_guid(request_writer_.handle())),
        reply_topic_(detail::create_reply_topic(participant, Service::reply_descriptor(),
                                                std::string(topics_.reply().name), &guid_)),
        reply_reader_(
            dds_create_reader(participant.handle(), reply_topic_.handle(), Qos(topics_.reply().profile).get(), nullptr),
            "create reply reader of " + service_name_),
        read_condition_(dds_create_readcondition(reply_reader_.handle(), DDS_ANY_STATE), "create read condition"),
        waitset_(participant) {
    waitset_.attach(read_condition_.handle());
    receiver_ = std::jthread([this](const std::stop_token& stop) { receive_loop(stop); });
  }

  Requester(const Requester&) = delete;
  Requester& operator=(const Requester&) = delete;

  // True once a service is matched both ways (it reads our requests, we read its replies).
  [[nodiscard]] bool wait_for_service(std::chrono::milliseconds timeout) const {
    return detail::wait_until_count(
        [this] {
          return std::min(detail::publication_matched_count(request_writer_.handle()),
                          detail::subscription_matched_count(reply_reader_.handle()));
        },
        1, timeout);
  }

  [[nodiscard]] Reply call(const Request& request, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    if (!wait_for_service(timeout)) {
      throw TimeoutError(fmt::format("no '{}' service matched within {} ms", service_name_, timeout.count()));
    }
    std::future<Reply> reply;
    std::int64_t sequence = 0;
    {
      std::lock_guard lock(mutex_);
      sequence = next_sequence_++;
      reply = pending_[sequence].get_future();
    }
    try {
      detail::OwnedSample<typename Service::RequestMessage> message(Service::request_descriptor());
      detail::write_request_header(message.get().header, guid_, sequence, service_name_);
      to_c(request, message.get().body);
      check(dds_write(request_writer_.handle(), &message.get()), "write request to " + service_name_);
    } catch (...) {
      forget(sequence);
      throw;
    }
    if (reply.wait_until(deadline) != std::future_status::ready) {
      forget(sequence);
      throw TimeoutError(fmt::format("no reply from the '{}' service within {} ms", service_name_, timeout.count()));
    }
    return reply.get();
  }

 private:
  void forget(std::int64_t sequence) {
    std::lock_guard lock(mutex_);
    pending_.erase(sequence);
  }

  // A reply, or why its call fails: a remote exception, or a reply that did not convert.
  struct Answer {
    std::int64_t sequence{0};
    std::variant<Reply, std::exception_ptr> outcome;
  };

  void receive_loop(const std::stop_token& stop) {
    detail::receive_until_stopped(waitset_, stop, "requester of '" + service_name_ + "'", [this] { take_replies(); });
  }

  void take_replies() {
    constexpr std::size_t kBatch = 32;
    auto answers = detail::take_converted<typename Service::ReplyMessage, kBatch>(
        reply_reader_.handle(), "take replies of " + service_name_,
        [this](const typename Service::ReplyMessage& message, const dds_sample_info_t& /*info*/) {
          return answer_of(message);
        });
    for (auto& answer : answers) deliver(std::move(answer));
  }

  [[nodiscard]] Answer answer_of(const typename Service::ReplyMessage& message) const {
    Answer answer{message.header.related_request_id.sequence_number, std::exception_ptr()};
    if (message.header.remote_ex != showme_v2_REMOTE_EX_OK) {
      answer.outcome = std::make_exception_ptr(RemoteError(fmt::format(
          "the '{}' service answered {}", service_name_, detail::remote_exception_name(message.header.remote_ex))));
      return answer;
    }
    try {
      Reply value;
      from_c(message.body, value);
      answer.outcome = std::move(value);
    } catch (const Error&) {
      answer.outcome = std::current_exception();
    }
    return answer;
  }

  void deliver(Answer answer) {
    std::lock_guard lock(mutex_);
    const auto found = pending_.find(answer.sequence);
    if (found == pending_.end()) return;  // its call timed out already
    if (auto* reply = std::get_if<Reply>(&answer.outcome)) {
      found->second.set_value(std::move(*reply));
    } else {
      found->second.set_exception(std::get<std::exception_ptr>(answer.outcome));
    }
    pending_.erase(found);
  }

  std::string service_name_;
  ServiceTopics<Service> topics_;
  Entity request_topic_;
  Entity request_writer_;
  detail::Guid guid_;
  Entity reply_topic_;
  Entity reply_reader_;
  Entity read_condition_;
  WaitSet waitset_;
  std::mutex mutex_;
  std::unordered_map<std::int64_t, std::promise<Reply>> pending_;
  std::int64_t next_sequence_{1};
  // Last: it starts once every other member exists, and is stopped and joined first.
  std::jthread receiver_;
};

}  // namespace showme::dds
