// libFuzzer harness for the Behavior Tree XML loader (BehaviorTree.CPP v4 task.xml): arbitrary
// bytes as a file. A rejection is a showme::Error; anything else escaping, a crash or a sanitizer
// report is a finding. An accepted tree is also written with to_xml and loaded again.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "showme/bt/behavior_tree_xml.hpp"
#include "showme/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  try {
    const showme::bt::BehaviorTree tree = showme::bt::load_behavior_tree(xml, "fuzz.xml");
    (void)showme::bt::load_behavior_tree(showme::bt::to_xml(tree), "fuzz-rewritten.xml");
  } catch (const showme::Error&) {}
  return 0;
}
