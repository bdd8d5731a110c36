// libFuzzer harness for the scene YAML loader (docs/formats.md): arbitrary bytes as a scene file. A
// rejection is a showme::Error; anything else escaping, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "showme/core/error.hpp"
#include "showme/core/scene_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)showme::parse_scene_description(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const showme::Error&) {}
  return 0;
}
