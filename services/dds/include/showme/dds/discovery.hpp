// What the domain's built-in discovery topics (DCPSPublication, DCPSSubscription) say of the
// writers and readers in it, for tools that list the live topics (showme topics). Cyclone's
// discovery fills them for every participant it meets, this process's own included.
#pragma once

#include <dds/dds.h>

#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "showme/dds/entity.hpp"
#include "showme/dds/participant.hpp"

namespace showme::dds {

// A topic and the live endpoints on it. Two type names on one topic name are two entries.
struct DiscoveredTopic {
  std::string name;
  std::string type;
  std::size_t writers{0};
  std::size_t readers{0};
  friend bool operator==(const DiscoveredTopic&, const DiscoveredTopic&) = default;
};

// Two built-in readers and the endpoints they have reported. Not thread safe.
class Discovery {
 public:
  explicit Discovery(const Participant& participant);

  // Takes what discovery reported since the last call, and returns the topics whose name starts
  // with `prefix` that have at least one live endpoint, sorted by name and type.
  [[nodiscard]] std::vector<DiscoveredTopic> topics(std::string_view prefix);

 private:
  struct Endpoint {
    std::string topic;
    std::string type;
    bool writer{false};
  };
  void take(dds_entity_t reader, bool writers);

  Entity publications_;
  Entity subscriptions_;
  // By instance handle, which a disposed endpoint's sample (without data) still carries.
  std::map<dds_instance_handle_t, Endpoint> endpoints_;
};

}  // namespace showme::dds
