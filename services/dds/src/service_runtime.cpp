#include "showme/dds/service_runtime.hpp"

#include <thread>

namespace showme::dds {

dds_domainid_t domain_of(int domain_id) {
  return domain_id >= 0 ? static_cast<dds_domainid_t>(domain_id) : domain_id_from_environment(0);
}

ServiceRuntime::ServiceRuntime(int domain_id) : participant_(domain_of(domain_id)) {}

void ServiceRuntime::wait_for_stop(std::chrono::milliseconds period) const {
  while (!stop_requested()) std::this_thread::sleep_for(period);
}

}  // namespace showme::dds
