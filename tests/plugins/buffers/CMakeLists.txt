vn_add_test(buffer_plugin_tests er_test.cpp)
