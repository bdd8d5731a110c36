// A fresh directory of a test's own under the system's temporary directory, removed with
// everything in it when the owner goes.
#pragma once

#include <filesystem>
#include <string>

namespace showme::testing {

class TemporaryDirectory {
 public:
  // Named after `stem`, the process and a random number, so tests running at once never share one.
  // Throws std::runtime_error when none can be made.
  explicit TemporaryDirectory(const std::string& stem);
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace showme::testing
