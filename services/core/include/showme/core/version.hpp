// The version of this showme build, printed by every command and written into its outputs.
#pragma once

#include <string_view>

namespace showme {

[[nodiscard]] std::string_view version();

}  // namespace showme
