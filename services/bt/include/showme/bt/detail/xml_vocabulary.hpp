// The element and attribute names of BehaviorTree.CPP v4 XML that the writer and loader share.
#pragma once

namespace showme::bt::detail::xml_vocabulary {

inline constexpr const char* kRootElement = "root";
inline constexpr const char* kFormatAttribute = "BTCPP_format";
inline constexpr const char* kFormatVersion = "4";
inline constexpr const char* kMainTreeAttribute = "main_tree_to_execute";
inline constexpr const char* kBehaviorTreeElement = "BehaviorTree";
inline constexpr const char* kTreeNodesModel = "TreeNodesModel";
inline constexpr const char* kActionElement = "Action";
inline constexpr const char* kInputPort = "input_port";
inline constexpr const char* kIdAttribute = "ID";
inline constexpr const char* kNameAttribute = "name";
inline constexpr const char* kTypeAttribute = "type";
inline constexpr const char* kDefaultAttribute = "default";

}  // namespace showme::bt::detail::xml_vocabulary
