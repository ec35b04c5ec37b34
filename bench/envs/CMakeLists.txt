# Benchmarks of the envs plugins.
vn_add_bench(bench_envs neighborhood_throughput.cpp)
target_link_libraries(bench_envs PRIVATE vn_uav)
