// Errors of the DDS layer. C return codes of the Cyclone DDS C API become exceptions here, and
// only here (check()); everything above sees showme::Error, and a timeout as TimeoutError.
#pragma once

#include <dds/dds.h>

#include <string>
#include <string_view>

#include "showme/core/error.hpp"

namespace showme::dds {

class DdsError : public Error {
 public:
  DdsError(std::string_view operation, dds_return_t code);
  [[nodiscard]] dds_return_t code() const noexcept { return code_; }

 private:
  dds_return_t code_;
};

// The service answered with a remote exception (DDS-RPC) instead of a reply.
class RemoteError : public Error {
 public:
  using Error::Error;
};

// Returns `code` when it is not an error. Else throws, naming `operation`: TimeoutError for
// DDS_RETCODE_TIMEOUT, DdsError (which keeps the code) for any other error.
dds_return_t check(dds_return_t code, std::string_view operation);

}  // namespace showme::dds
