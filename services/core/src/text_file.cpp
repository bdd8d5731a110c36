#include "showme/core/text_file.hpp"

#include <fmt/format.h>

#include <cctype>
#include <fstream>
#include <sstream>

#include "showme/core/error.hpp"

namespace showme {

std::string read_text_file(const std::filesystem::path& path, std::string_view what) {
  std::ifstream input(path, std::ios::binary);
  if (!input) throw InvalidInputError(fmt::format("{}: cannot open the {}", path.string(), what));
  std::stringstream text;
  text << input.rdbuf();
  if (input.bad()) throw InvalidInputError(fmt::format("{}: cannot read the {}", path.string(), what));
  return text.str();
}

void write_text_file(const std::filesystem::path& path, const std::string& contents, std::string_view what) {
  const auto staging = std::filesystem::path(path.string() + ".partial");
  {
    std::ofstream output(staging, std::ios::binary | std::ios::trunc);
    output << contents;
    if (!output) throw OutputError(fmt::format("{}: cannot write the {}", path.string(), what));
  }
  std::error_code error;
  std::filesystem::rename(staging, path, error);
  if (error) throw OutputError(fmt::format("{}: cannot write the {}: {}", path.string(), what, error.message()));
}

std::string file_name_of(std::string_view name) {
  std::string file;
  for (const unsigned char c : name) {
    if (std::isalnum(c) != 0 || c == '-' || c == '_') {
      file += static_cast<char>(c);
    } else {
      file += fmt::format("%{:02X}", c);
    }
  }
  return file.empty() ? std::string("%") : file;
}

}  // namespace showme
