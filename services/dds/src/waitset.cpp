#include "showme/dds/waitset.hpp"

#include "showme/dds/error.hpp"

namespace showme::dds {

WaitSet::WaitSet(const Participant& participant)
    : waitset_(dds_create_waitset(participant.handle()), "create waitset"),
      guard_(dds_create_guardcondition(participant.handle()), "create guard condition") {
  attach(guard_.handle());
}

void WaitSet::attach(dds_entity_t condition) {
  check(dds_waitset_attach(waitset_.handle(), condition, condition), "attach condition to waitset");
}

void WaitSet::wake() { check(dds_set_guardcondition(guard_.handle(), true), "trigger guard condition"); }

bool WaitSet::woken() const {
  bool triggered = false;
  check(dds_read_guardcondition(guard_.handle(), &triggered), "read guard condition");
  return triggered;
}

bool WaitSet::wait(std::chrono::nanoseconds timeout) {
  const dds_return_t count = check(dds_waitset_wait(waitset_.handle(), nullptr, 0, timeout.count()), "wait on waitset");
  return count > 0;
}

}  // namespace showme::dds
