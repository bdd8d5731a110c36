#include "temporary_directory.hpp"

#include <unistd.h>

#include <random>
#include <stdexcept>
#include <system_error>

namespace showme::testing {

TemporaryDirectory::TemporaryDirectory(const std::string& stem) {
  std::random_device random;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const auto candidate = std::filesystem::temp_directory_path() /
                           (stem + "-" + std::to_string(::getpid()) + "-" + std::to_string(random()));
    std::error_code error;
    if (std::filesystem::create_directory(candidate, error)) {
      path_ = candidate;
      return;
    }
  }
  throw std::runtime_error("cannot create a temporary directory for " + stem);
}

TemporaryDirectory::~TemporaryDirectory() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace showme::testing
