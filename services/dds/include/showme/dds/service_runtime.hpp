// What every DDS program of showme does the same way: its --domain option (else SHOWME_DOMAIN_ID,
// else 0), its participant in that domain, and its loop until SIGINT or SIGTERM asks it to stop.
// A service main keeps only its own options, its adapters and what its loop does; the option
// itself is in domain_option.hpp.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <string>

#include "showme/core/shutdown_signal.hpp"
#include "showme/dds/participant.hpp"

namespace showme::dds {

// The value of a --domain option that was not given (domain_option.hpp).
inline constexpr int kDomainFromEnvironment = -1;

// The domain a --domain value means: itself when given, else SHOWME_DOMAIN_ID, else 0. Throws
// InvalidInputError for a SHOWME_DOMAIN_ID that is not a domain id.
[[nodiscard]] dds_domainid_t domain_of(int domain_id);

// A service's membership of its domain and its stop request. One per process (ShutdownSignal's
// rule); the participant outlives every endpoint created from it after the runtime.
class ServiceRuntime {
 public:
  // Joins domain_of(domain_id), then takes SIGINT and SIGTERM as a request to stop.
  explicit ServiceRuntime(int domain_id);

  [[nodiscard]] const Participant& participant() const noexcept { return participant_; }
  [[nodiscard]] dds_domainid_t domain() const noexcept { return participant_.domain_id(); }
  [[nodiscard]] const ShutdownSignal& shutdown() const noexcept { return shutdown_; }
  [[nodiscard]] bool stop_requested() const noexcept { return shutdown_.requested(); }

  // Calls `step` until a signal asks to stop; each call should return within a fraction of a
  // second (a wait with a timeout), so that the stop is seen.
  template <class Step>
  void run(Step&& step) const {
    while (!stop_requested()) step();
  }
  // Waits for a signal, looking every `period`: for a service whose work runs on other threads.
  void wait_for_stop(std::chrono::milliseconds period = std::chrono::milliseconds(50)) const;

 private:
  Participant participant_;
  ShutdownSignal shutdown_;
};

}  // namespace showme::dds
