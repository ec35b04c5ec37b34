# vn-conform: the conformance suite, one GoogleTest program run against a plugin .so.
find_package(GTest REQUIRED)
add_executable(vn-conform
  conform.cpp memory_buffer.cpp plugin_checks.cpp env_checks.cpp buffer_checks.cpp agent_checks.cpp reward_checks.cpp)
target_link_libraries(vn-conform PRIVATE VizNav::hosting GTest::gtest CLI11::CLI11)
install(TARGETS vn-conform RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
