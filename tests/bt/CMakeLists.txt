# Unit tests of showme_bt (task.xml: docs/formats.md; the tree: docs/algorithm.md, "Behavior
# Tree"). tinyxml2 is found here as well because the XML test walks the written file
# independently of the library's own loader.
find_package(tinyxml2 REQUIRED)

foreach(_unit pose_text node_registry activity_tree behavior_tree_loader)
  showme_add_test(test_bt_${_unit} SOURCES test_${_unit}.cpp DEPENDS showme::showme_bt)
endforeach()
showme_add_test(test_bt_behavior_tree_xml
  SOURCES test_behavior_tree_xml.cpp DEPENDS showme::showme_bt tinyxml2::tinyxml2)
