#include "showme/dds/detail/rpc_support.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstring>
#include <thread>
#include <vector>

#include "showme/dds/detail/c_sequence.hpp"
#include "showme/dds/error.hpp"
#include "showme/dds/writer.hpp"

namespace showme::dds::detail {
namespace {

// A GUID is a 12-byte participant prefix followed by a 4-byte entity id.
constexpr std::size_t kGuidPrefixLength = 12;

// Replies of both services start with their ReplyHeader (the first member of every *ReplyMessage).
bool is_reply_to_client(const void* sample, void* client) {
  const auto* header = static_cast<const showme_v2_ReplyHeader*>(sample);
  const auto* guid = static_cast<const Guid*>(client);
  return std::equal(guid->begin(), guid->end(), std::begin(header->related_request_id.writer_guid.value));
}

}  // namespace

Guid entity_guid(dds_entity_t entity) {
  dds_guid_t guid{};
  check(dds_get_guid(entity, &guid), "get GUID");
  Guid result{};
  std::copy(std::begin(guid.v), std::end(guid.v), result.begin());
  return result;
}

std::string to_string(const Guid& guid) {
  std::string text;
  for (std::size_t i = 0; i < guid.size(); ++i) {
    text += fmt::format("{:02x}", guid[i]);
    if (i == 3 || i == 7 || i == 11) text += ':';
  }
  return text;
}

void write_request_header(showme_v2_RequestHeader& header, const Guid& client, std::int64_t sequence,
                          const std::string& service_name) {
  std::copy(client.begin(), client.end(), std::begin(header.request_id.writer_guid.value));
  header.request_id.sequence_number = sequence;
  header.instance_name = copy_string(service_name);
}

Entity create_reply_topic(const Participant& participant, const dds_topic_descriptor_t* descriptor,
                          const std::string& name, const Guid* client) {
  Entity topic = create_topic(participant, descriptor, name);
  dds_topic_filter filter{};
  filter.mode = DDS_TOPIC_FILTER_SAMPLE_ARG;
  filter.f.sample_arg = &is_reply_to_client;
  filter.arg = const_cast<Guid*>(client);  // NOLINT: Cyclone's filter argument is a plain void*
  check(dds_set_topic_filter_extended(topic.handle(), &filter), "set reply filter on " + name);
  return topic;
}

bool wait_for_client_reader(dds_entity_t writer, const Guid& client, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::vector<dds_instance_handle_t> readers(16);
  while (true) {
    const dds_return_t count =
        check(dds_get_matched_subscriptions(writer, readers.data(), readers.size()), "get matched subscriptions");
    if (static_cast<std::size_t>(count) > readers.size()) {
      readers.resize(static_cast<std::size_t>(count));
      continue;
    }
    for (dds_return_t i = 0; i < count; ++i) {
      dds_builtintopic_endpoint_t* endpoint =
          dds_get_matched_subscription_data(writer, readers[static_cast<std::size_t>(i)]);
      if (endpoint == nullptr) continue;
      const bool same_participant =
          std::equal(client.begin(), client.begin() + kGuidPrefixLength, std::begin(endpoint->participant_key.v));
      dds_builtintopic_free_endpoint(endpoint);
      if (same_participant) return true;
    }
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

std::string remote_exception_name(showme_v2_RemoteExceptionCode code) {
  switch (code) {
    case showme_v2_REMOTE_EX_OK:
      return "REMOTE_EX_OK";
    case showme_v2_REMOTE_EX_UNSUPPORTED:
      return "REMOTE_EX_UNSUPPORTED";
    case showme_v2_REMOTE_EX_INVALID_ARGUMENT:
      return "REMOTE_EX_INVALID_ARGUMENT (the request was refused as invalid)";
    case showme_v2_REMOTE_EX_OUT_OF_RESOURCES:
      return "REMOTE_EX_OUT_OF_RESOURCES";
    case showme_v2_REMOTE_EX_UNKNOWN_OPERATION:
      return "REMOTE_EX_UNKNOWN_OPERATION";
    case showme_v2_REMOTE_EX_UNKNOWN_EXCEPTION:
      return "REMOTE_EX_UNKNOWN_EXCEPTION (the handler failed)";
  }
  return fmt::format("remote exception {}", static_cast<int>(code));
}

void receive_until_stopped(WaitSet& waitset, const std::stop_token& stop, const std::string& owner,
                           const std::function<void()>& take) {
  // Runs in the thread that asks to stop, which must not see an exception; a wake that fails
  // leaves the wait's timeout to notice.
  const std::stop_callback wake(stop, [&waitset, &owner]() noexcept {
    try {
      waitset.wake();
    } catch (const Error& error) {
      spdlog::error("{}: cannot stop its receiver: {}", owner, error.what());
    }
  });
  while (!stop.stop_requested()) {
    try {
      (void)waitset.wait(std::chrono::seconds(1));
      if (stop.stop_requested()) return;
      take();
    } catch (const Error& error) {
      spdlog::error("{}: {}", owner, error.what());
    }
  }
}

}  // namespace showme::dds::detail
