// Reading a whole input file, with the error every showme reader gives when it cannot.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace showme {

// Throws InvalidInputError "<path>: cannot open the <what>" when the file cannot be read.
[[nodiscard]] std::string read_text_file(const std::filesystem::path& path, std::string_view what);

}  // namespace showme
