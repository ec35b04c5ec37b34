# Tests of the buffer plugins and the SDK's transition store they share.
vn_add_test(buffer_plugin_tests er_test.cpp per_test.cpp priority_tree_test.cpp transition_store_test.cpp)
target_include_directories(buffer_plugin_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/buffers/per)
