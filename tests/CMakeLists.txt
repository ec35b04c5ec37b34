find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(fixtures)

# Unit tests of the SDK and the host, with the real shipped plugins.
add_executable(unit_tests
  unit/rng_test.cpp unit/params_test.cpp unit/config_test.cpp unit/exploration_test.cpp
  unit/pendulum_test.cpp unit/er_test.cpp unit/trainer_test.cpp unit/plugin_loader_test.cpp)
target_include_directories(unit_tests PRIVATE unit)
target_link_libraries(unit_tests PRIVATE vnhost_core GTest::gtest_main)
add_dependencies(unit_tests vn_env_pendulum vn_agent_random vn_buffer_er vn_reward_env_reward vn_test_fixtures)
target_compile_definitions(unit_tests PRIVATE
  VN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VN_FIXTURE_DIR="${VN_FIXTURE_DIR}")
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)

# End-to-end: the vnhost executable as a user runs it, good input and bad.
add_executable(e2e_tests e2e/quickstart_test.cpp e2e/bad_input_test.cpp e2e/cli_test.cpp e2e/run_vnhost.cpp)
target_include_directories(e2e_tests PRIVATE e2e)
target_link_libraries(e2e_tests PRIVATE vnhost_core GTest::gtest_main)
add_dependencies(e2e_tests vnhost vn_env_pendulum vn_agent_random vn_buffer_er vn_reward_env_reward vn_test_fixtures)
target_compile_definitions(e2e_tests PRIVATE
  VN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VN_FIXTURE_DIR="${VN_FIXTURE_DIR}"
  VNHOST="$<TARGET_FILE:vnhost>")
gtest_discover_tests(e2e_tests DISCOVERY_TIMEOUT 60)
