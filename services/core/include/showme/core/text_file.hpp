// Reading a whole input file, and writing one whole output file, with the errors every showme
// reader and writer gives when it cannot.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace showme {

// Throws InvalidInputError "<path>: cannot open the <what>" when the file cannot be read.
[[nodiscard]] std::string read_text_file(const std::filesystem::path& path, std::string_view what);

// Writes `contents` beside `path` and renames it into place, so the file appears complete or not
// at all; throws OutputError "<path>: cannot write the <what>" when it cannot.
void write_text_file(const std::filesystem::path& path, const std::string& contents, std::string_view what);

// A name (a demonstration's, from the wire) as a file name: letters, digits, '-' and '_' kept,
// every other byte as %XX, so two names never share a file and none escapes its directory.
[[nodiscard]] std::string file_name_of(std::string_view name);

}  // namespace showme
