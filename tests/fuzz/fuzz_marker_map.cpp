// libFuzzer harness for the marker map YAML loader: arbitrary bytes as a marker map file. A
// rejection is a showme::Error; anything else escaping, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "showme/core/error.hpp"
#include "showme/perception/marker_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)showme::perception::parse_marker_map(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const showme::Error&) {}
  return 0;
}
