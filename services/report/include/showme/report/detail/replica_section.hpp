// The report's replica section (the paper's Fig. 15) from a replica record alone: the workcell
// from above with the tip's and the objects' paths and their initial and final arrangements, and
// each placement's achieved pose relative to its target against the demonstrated one.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace showme::report::detail {

// The top-down view declares its drawing's ranges (data-x-min, data-x-max, data-y-min,
// data-y-max, metres in the table frame), and each path is a <polyline data-path="tip"> or
// data-path="<object>", so a reader can map pixels back to positions. Throws InvalidInputError
// naming the field for a record without what is drawn.
[[nodiscard]] std::string replica_section_html(const nlohmann::ordered_json& record);

}  // namespace showme::report::detail
