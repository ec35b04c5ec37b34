# Tests of the buffer plugins (the SDK's transition store they share is tested in unit/).
vn_add_test(buffer_plugin_tests er_test.cpp per_test.cpp priority_tree_test.cpp)
target_link_libraries(buffer_plugin_tests PRIVATE vn_per_parts)
