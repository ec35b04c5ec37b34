find_package(benchmark REQUIRED)

add_executable(bench_host host_throughput.cpp)
target_link_libraries(bench_host PRIVATE vnhost_core benchmark::benchmark)
add_dependencies(bench_host vn_env_pendulum vn_agent_random vn_buffer_er vn_reward_env_reward)
target_compile_definitions(bench_host PRIVATE VN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
