# Benchmarks of the agent plugins: one learn() call of td3 and ddpg, and plain Eigen products.
vn_add_bench(bench_agents agent_update.cpp)
target_link_libraries(bench_agents PRIVATE VizNav::nn)
