#include "dds_ports.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <thread>

#include "showme/core/error.hpp"
#include "showme/dds/topic_names.hpp"

namespace showme::perception {

DdsPosesSink::DdsPosesSink(const dds::Participant& participant, const dds::Topic<FramePoses>& topic)
    : writer_(participant, topic) {}

bool DdsPosesSink::wait_for_subscribers(int count, double timeout_s,
                                        const std::function<bool()>& stop_requested) const {
  using namespace std::chrono;
  const auto deadline = steady_clock::now() + duration<double>(timeout_s);
  while (writer_.matched_readers() < static_cast<std::uint32_t>(std::max(count, 0))) {
    if (stop_requested()) return false;
    if (steady_clock::now() >= deadline) {
      throw TimeoutError(
          fmt::format("{} of {} subscribers matched within {} s", writer_.matched_readers(), count, timeout_s));
    }
    std::this_thread::sleep_for(milliseconds(10));
  }
  return true;
}

}  // namespace showme::perception
