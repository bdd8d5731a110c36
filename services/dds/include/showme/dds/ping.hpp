// The sample `showme bench dds` sends back and forth to time the typed layer's round trip: a
// counter that pairs each reply with its request, and bytes that give the sample its size. It
// belongs to the DDS layer because it measures the layer, not the domain.
#pragma once

#include <cstdint>
#include <vector>

namespace showme::dds {

struct Ping {
  std::uint32_t stream{0};  // the key: one instance per stream, as ddsperf's keyval
  std::uint32_t counter{0};
  std::vector<std::uint8_t> payload;

  bool operator==(const Ping&) const = default;
};

}  // namespace showme::dds
