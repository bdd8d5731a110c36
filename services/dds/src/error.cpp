#include "showme/dds/error.hpp"

#include <fmt/format.h>

namespace showme::dds {
namespace {

std::string failure(std::string_view operation, dds_return_t code) {
  return fmt::format("DDS: {} failed: {}", operation, dds_strretcode(code));
}

}  // namespace

DdsError::DdsError(std::string_view operation, dds_return_t code) : Error(failure(operation, code)), code_(code) {}

dds_return_t check(dds_return_t code, std::string_view operation) {
  if (code >= 0) return code;
  if (code == DDS_RETCODE_TIMEOUT) throw TimeoutError(failure(operation, code));
  throw DdsError(operation, code);
}

}  // namespace showme::dds
