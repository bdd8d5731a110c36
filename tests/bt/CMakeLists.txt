# Unit tests of showme_bt (task.xml: docs/formats.md; docs/algorithm.md, "Behavior Tree"). The parent has done
# include(GoogleTest) and find_package(GTest). tinyxml2 is found here as well because the XML
# test walks the written file independently of the library's own loader.
find_package(tinyxml2 REQUIRED)

foreach(unit IN ITEMS pose_text node_registry activity_tree behavior_tree_xml
                      behavior_tree_loader)
  add_executable(test_bt_${unit} test_${unit}.cpp)
  target_link_libraries(test_bt_${unit} PRIVATE showme::showme_bt GTest::gtest_main)
  showme_target_defaults(test_bt_${unit})
  gtest_discover_tests(test_bt_${unit})
endforeach()

target_link_libraries(test_bt_behavior_tree_xml PRIVATE tinyxml2::tinyxml2)
