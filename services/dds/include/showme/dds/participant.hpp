// A domain participant: the process's membership of one DDS domain. Every reader, writer and
// service endpoint of showme is created from one.
#pragma once

#include <dds/dds.h>

#include <cstdint>

#include "showme/dds/entity.hpp"

namespace showme::dds {

class Participant {
 public:
  // The configuration is Cyclone's: CYCLONEDDS_URI, set by every showme script to the loopback
  // or multi-host file of deploy/cyclonedds/.
  explicit Participant(dds_domainid_t domain_id);

  [[nodiscard]] dds_entity_t handle() const noexcept { return entity_.handle(); }
  [[nodiscard]] dds_domainid_t domain_id() const noexcept { return domain_id_; }

 private:
  dds_domainid_t domain_id_;
  Entity entity_;
};

// The domain id from SHOWME_DOMAIN_ID when set (0–232), else `fallback`.
[[nodiscard]] dds_domainid_t domain_id_from_environment(dds_domainid_t fallback = 0);

}  // namespace showme::dds
