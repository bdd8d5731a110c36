// The service side of DDS request/reply: a pool of workers runs the handler on requests from any
// number of clients, and each reply goes to the client that asked (its header names the request).
// A handler that throws InvalidInputError answers REMOTE_EX_INVALID_ARGUMENT; any other
// exception REMOTE_EX_UNKNOWN_EXCEPTION. The service itself keeps running.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>

#include "showme/dds/detail/loaned_samples.hpp"
#include "showme/dds/detail/owned_sample.hpp"
#include "showme/dds/detail/rpc_support.hpp"
#include "showme/dds/qos.hpp"
#include "showme/dds/topic_names.hpp"
#include "showme/dds/waitset.hpp"
#include "showme/dds/writer.hpp"

namespace showme::dds {

struct ReplierOptions {
  std::string service_name;  // empty: the service's default name
  std::size_t workers{4};
  std::chrono::milliseconds reply_match_timeout{2000};
};

template <class Service>
class Replier {
 public:
  using Request = typename Service::Request;
  using Reply = typename Service::Reply;
  using Handler = std::function<Reply(const Request&)>;

  Replier(const Participant& participant, Handler handler, ReplierOptions options = {})
      : options_(with_defaults(std::move(options))),
        handler_(std::move(handler)),
        topics_(options_.service_name),
        request_topic_(detail::create_topic(participant, Service::request_descriptor(), topics_.request().name)),
        request_reader_(dds_create_reader(participant.handle(), request_topic_.handle(),
                                          Qos(topics_.request().profile).get(), nullptr),
                        "create request reader of " + options_.service_name),
        reply_topic_(detail::create_topic(participant, Service::reply_descriptor(), topics_.reply().name)),
        reply_writer_(
            dds_create_writer(participant.handle(), reply_topic_.handle(), Qos(topics_.reply().profile).get(), nullptr),
            "create reply writer of " + options_.service_name),
        read_condition_(dds_create_readcondition(request_reader_.handle(), DDS_ANY_STATE), "create read condition"),
        waitset_(participant) {
    waitset_.attach(read_condition_.handle());
    // The threads are the last members: a throw here stops and joins those already started.
    for (std::size_t i = 0; i < options_.workers; ++i) {
      workers_.emplace_back([this](const std::stop_token& stop) { work(stop); });
    }
    receiver_ = std::jthread([this](const std::stop_token& stop) { receive_loop(stop); });
  }

  // Every thread is asked to stop at once; the jthread members then join them, first of all.
  ~Replier() {
    receiver_.request_stop();
    for (auto& worker : workers_) worker.request_stop();
  }

  Replier(const Replier&) = delete;
  Replier& operator=(const Replier&) = delete;

  [[nodiscard]] std::uint64_t served() const noexcept { return served_.load(); }
  [[nodiscard]] const std::string& service_name() const noexcept { return options_.service_name; }

 private:
  struct Job {
    detail::Guid client{};
    std::int64_t sequence{0};
    std::optional<Request> request;  // empty when the sample did not convert
    std::string problem;
  };

  static ReplierOptions with_defaults(ReplierOptions options) {
    if (options.service_name.empty()) options.service_name = std::string(Service::kDefaultName);
    options.workers = std::max<std::size_t>(options.workers, 1);
    return options;
  }

  void receive_loop(const std::stop_token& stop) {
    detail::receive_until_stopped(waitset_, stop, "replier of '" + options_.service_name + "'",
                                  [this] { take_requests(); });
  }

  // A request that does not convert still makes a job: its client gets REMOTE_EX_INVALID_ARGUMENT.
  static Job job_of(const typename Service::RequestMessage& message, const dds_sample_info_t& /*info*/) {
    Job job;
    std::copy(std::begin(message.header.request_id.writer_guid.value),
              std::end(message.header.request_id.writer_guid.value), job.client.begin());
    job.sequence = message.header.request_id.sequence_number;
    try {
      Request request;
      from_c(message.body, request);
      job.request = std::move(request);
    } catch (const Error& error) {
      job.problem = error.what();
    }
    return job;
  }

  void take_requests() {
    constexpr std::size_t kBatch = 32;
    auto jobs = detail::take_converted<typename Service::RequestMessage, kBatch>(
        request_reader_.handle(), "take requests of " + options_.service_name, &Replier::job_of);
    if (jobs.empty()) return;
    {
      std::lock_guard lock(mutex_);
      for (auto& job : jobs) jobs_.push_back(std::move(job));
    }
    jobs_ready_.notify_all();
  }

  void work(const std::stop_token& stop) {
    while (true) {
      Job job;
      {
        std::unique_lock lock(mutex_);
        // A replier that stops drops the jobs still queued.
        jobs_ready_.wait(lock, stop, [this] { return !jobs_.empty(); });
        if (stop.stop_requested()) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      try {
        answer(job);
      } catch (const Error& error) {
        spdlog::error("replier of '{}': cannot answer request {} of {}: {}", options_.service_name, job.sequence,
                      detail::to_string(job.client), error.what());
      }
    }
  }

  void answer(const Job& job) {
    Reply reply{};
    auto remote_ex = showme_v2_REMOTE_EX_OK;
    if (!job.request) {
      remote_ex = showme_v2_REMOTE_EX_INVALID_ARGUMENT;
      spdlog::warn("replier of '{}': invalid request from {}: {}", options_.service_name, detail::to_string(job.client),
                   job.problem);
    } else {
      try {
        reply = handler_(*job.request);
      } catch (const InvalidInputError& error) {
        remote_ex = showme_v2_REMOTE_EX_INVALID_ARGUMENT;
        spdlog::warn("replier of '{}': invalid request: {}", options_.service_name, error.what());
      } catch (const std::exception& error) {
        remote_ex = showme_v2_REMOTE_EX_UNKNOWN_EXCEPTION;
        spdlog::error("replier of '{}': handler failed: {}", options_.service_name, error.what());
      }
    }
    if (!detail::wait_for_client_reader(reply_writer_.handle(), job.client, options_.reply_match_timeout)) {
      spdlog::warn("replier of '{}': client {} has no reply reader; reply to request {} dropped", options_.service_name,
                   detail::to_string(job.client), job.sequence);
      return;
    }
    detail::OwnedSample<typename Service::ReplyMessage> message(Service::reply_descriptor());
    std::copy(job.client.begin(), job.client.end(),
              std::begin(message.get().header.related_request_id.writer_guid.value));
    message.get().header.related_request_id.sequence_number = job.sequence;
    message.get().header.remote_ex = remote_ex;
    to_c(reply, message.get().body);
    ++served_;
    check(dds_write(reply_writer_.handle(), &message.get()), "write reply of " + options_.service_name);
  }

  ReplierOptions options_;
  Handler handler_;
  ServiceTopics<Service> topics_;
  Entity request_topic_;
  Entity request_reader_;
  Entity reply_topic_;
  Entity reply_writer_;
  Entity read_condition_;
  WaitSet waitset_;
  std::mutex mutex_;
  std::condition_variable_any jobs_ready_;
  std::deque<Job> jobs_;
  std::atomic<std::uint64_t> served_{0};
  // Last, so that every other member exists before they start and outlives them.
  std::vector<std::jthread> workers_;
  std::jthread receiver_;
};

}  // namespace showme::dds
