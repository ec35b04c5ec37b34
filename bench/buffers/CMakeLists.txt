# Benchmarks of the buffer plugins: per and er at 2^20 small transitions, er at 64x64
# RGB + depth, the priority tree's parts, and bytes per transition.
vn_add_bench(bench_buffers per_bench.cpp er_bench.cpp memory_bench.cpp)
target_link_libraries(bench_buffers PRIVATE vn_per_parts benchmark::benchmark_main)
