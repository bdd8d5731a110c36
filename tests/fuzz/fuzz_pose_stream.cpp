// libFuzzer harness for the pose-stream CSV reader (docs/formats.md): arbitrary bytes as a CSV file. A
// rejection is a showme::Error; anything else escaping, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "showme/core/error.hpp"
#include "showme/core/pose_stream.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream input(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const showme::PoseStream stream = showme::read_pose_stream(input, "fuzz.csv");
    // An accepted stream is also written and read again, so the writer runs on every accepted input.
    std::ostringstream written;
    showme::write_pose_stream(written, stream);
    std::istringstream reread(written.str());
    (void)showme::read_pose_stream(reread, "fuzz-rewritten.csv");
  } catch (const showme::Error&) {}
  return 0;
}
