#include "showme/dds/discovery.hpp"

#include <algorithm>
#include <tuple>

#include "showme/dds/detail/loaned_samples.hpp"

namespace showme::dds {

Discovery::Discovery(const Participant& participant)
    : publications_(dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
                    "create a reader of DCPSPublication"),
      subscriptions_(dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr),
                     "create a reader of DCPSSubscription") {}

void Discovery::take(dds_entity_t reader, bool writers) {
  constexpr std::size_t kBatch = 64;
  while (true) {
    const auto batch = detail::LoanedSamples<dds_builtintopic_endpoint_t, kBatch>::take(
        reader, writers ? "take from DCPSPublication" : "take from DCPSSubscription");
    if (batch.empty()) return;
    for (const auto sample : batch) {
      if (sample.info.instance_state != DDS_IST_ALIVE) {
        endpoints_.erase(sample.info.instance_handle);
      } else if (sample.info.valid_data) {
        endpoints_[sample.info.instance_handle] =
            Endpoint{sample.data.topic_name != nullptr ? sample.data.topic_name : "",
                     sample.data.type_name != nullptr ? sample.data.type_name : "", writers};
      }
    }
  }
}

std::vector<DiscoveredTopic> Discovery::topics(std::string_view prefix) {
  take(publications_.handle(), true);
  take(subscriptions_.handle(), false);
  std::vector<DiscoveredTopic> topics;
  for (const auto& entry : endpoints_) {
    // Not a structured binding: clang 14 cannot capture one in the lambda below.
    const auto& endpoint = entry.second;
    if (!endpoint.topic.starts_with(prefix)) continue;
    auto found = std::find_if(topics.begin(), topics.end(), [&](const DiscoveredTopic& topic) {
      return topic.name == endpoint.topic && topic.type == endpoint.type;
    });
    if (found == topics.end()) found = topics.insert(topics.end(), DiscoveredTopic{endpoint.topic, endpoint.type});
    ++(endpoint.writer ? found->writers : found->readers);
  }
  std::sort(topics.begin(), topics.end(), [](const DiscoveredTopic& a, const DiscoveredTopic& b) {
    return std::tie(a.name, a.type) < std::tie(b.name, b.type);
  });
  return topics;
}

}  // namespace showme::dds
