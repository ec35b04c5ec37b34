vn_add_test(env_plugin_tests pendulum_test.cpp)
