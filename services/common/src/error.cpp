#include "showme/dds/error.hpp"

#include <fmt/format.h>

namespace showme::dds {

DdsError::DdsError(std::string_view operation, dds_return_t code)
    : Error(fmt::format("DDS: {} failed: {}", operation, dds_strretcode(code))), code_(code) {}

dds_return_t check(dds_return_t code, std::string_view operation) {
  if (code < 0) throw DdsError(operation, code);
  return code;
}

}  // namespace showme::dds
