#include "showme/dds/participant.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <string>

#include "showme/dds/error.hpp"

namespace showme::dds {

Participant::Participant(dds_domainid_t domain_id)
    : domain_id_(domain_id),
      entity_(dds_create_participant(domain_id, nullptr, nullptr),
              fmt::format("create participant on domain {} (is CYCLONEDDS_URI a valid configuration?)", domain_id)) {}

dds_domainid_t domain_id_from_environment(dds_domainid_t fallback) {
  const char* text = std::getenv("SHOWME_DOMAIN_ID");
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  // Cyclone maps domain ids above 232 to ports past 65535 with the default port mapping.
  if (*end != '\0' || value < 0 || value > 232) {
    throw InvalidInputError(fmt::format("SHOWME_DOMAIN_ID='{}' is not a domain id from 0 to 232", text));
  }
  return static_cast<dds_domainid_t>(value);
}

}  // namespace showme::dds
