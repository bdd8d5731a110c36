#include <fmt/format.h>

#include "showme/dds/topic_names.hpp"
#include "showme/dds/writer.hpp"

namespace showme::dds {

namespace detail {

std::string service_topic_name(std::string_view service, std::string_view direction) {
  return fmt::format("showme/v2/{}/{}", service, direction);
}

// Each reader and writer gets a topic entity of its own: Cyclone allows several per name, and a
// content filter is set per topic entity.
Entity create_topic(const Participant& participant, const dds_topic_descriptor_t* descriptor, std::string_view name) {
  const std::string topic_name(name);
  return Entity(dds_create_topic(participant.handle(), descriptor, topic_name.c_str(), nullptr, nullptr),
                fmt::format("create topic '{}' of type {}", topic_name, descriptor->m_typename));
}

std::uint32_t publication_matched_count(dds_entity_t writer) {
  dds_publication_matched_status_t status{};
  check(dds_get_publication_matched_status(writer, &status), "get publication matched status");
  return status.current_count;
}

std::uint32_t subscription_matched_count(dds_entity_t reader) {
  dds_subscription_matched_status_t status{};
  check(dds_get_subscription_matched_status(reader, &status), "get subscription matched status");
  return status.current_count;
}

}  // namespace detail
}  // namespace showme::dds
