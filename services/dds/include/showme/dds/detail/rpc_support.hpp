// The untyped half of request/reply: client identities, the reply filter, and waiting until a
// service's reply writer has matched a client's reader.
#pragma once

#include <dds/dds.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <stop_token>
#include <string>

#include "showme/dds/entity.hpp"
#include "showme/dds/participant.hpp"
#include "showme/dds/waitset.hpp"
#include "showme_rpc.h"

namespace showme::dds::detail {

using Guid = std::array<std::uint8_t, 16>;

[[nodiscard]] Guid entity_guid(dds_entity_t entity);
[[nodiscard]] std::string to_string(const Guid& guid);

void write_request_header(showme_v2_RequestHeader& header, const Guid& client, std::int64_t sequence,
                          const std::string& service_name);

// A topic entity for the reply topic whose filter lets through only replies to `client`, so each
// client's reader holds its own replies and nobody else's. `client` must outlive the topic.
[[nodiscard]] Entity create_reply_topic(const Participant& participant, const dds_topic_descriptor_t* descriptor,
                                        const std::string& name, const Guid* client);

// True once `writer` has matched a reader of the participant that owns the entity `client`
// (same GUID prefix), false when the timeout passes first. A reply written before that match
// would be lost, since the reply topic is volatile.
[[nodiscard]] bool wait_for_client_reader(dds_entity_t writer, const Guid& client, std::chrono::milliseconds timeout);

[[nodiscard]] std::string remote_exception_name(showme_v2_RemoteExceptionCode code);

// The receiving thread of a requester or replier: runs `take` whenever the waitset triggers,
// until `stop` is requested (which wakes the waitset). An error is logged naming `owner`, and
// the thread goes on.
void receive_until_stopped(WaitSet& waitset, const std::stop_token& stop, const std::string& owner,
                           const std::function<void()>& take);

}  // namespace showme::dds::detail
