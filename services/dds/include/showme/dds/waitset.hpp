// A waitset with a guard condition, so a thread blocked on data can be woken to stop.
#pragma once

#include <chrono>

#include "showme/dds/entity.hpp"
#include "showme/dds/participant.hpp"

namespace showme::dds {

class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);
  void attach(dds_entity_t condition);
  // Wakes every wait() now and from now on.
  void wake();
  // Blocks until an attached condition triggers or the timeout passes; false on timeout.
  [[nodiscard]] bool wait(std::chrono::nanoseconds timeout);
  [[nodiscard]] bool woken() const;

 private:
  Entity waitset_;
  Entity guard_;
};

}  // namespace showme::dds
