// Polling for discovery: matches are few and short-lived to wait for, so a short sleep loop
// is simpler and as prompt as a waitset on the matched status.
#pragma once

#include <chrono>
#include <cstdint>
#include <thread>

namespace showme::dds::detail {

template <class Count>
bool wait_until_count(Count count, std::uint32_t at_least, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (count() < at_least) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

}  // namespace showme::dds::detail
