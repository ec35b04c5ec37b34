# Benchmarks of the drone worlds (neighborhood, city).
vn_add_bench(bench_envs drone_worlds.cpp)
target_link_libraries(bench_envs PRIVATE VizNav::uav)
