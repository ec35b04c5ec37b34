find_package(benchmark REQUIRED)

# vn_add_bench(NAME SOURCES...): a Google Benchmark program, run after the plugins are built.
function(vn_add_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE vnhost_core benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE VN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} vn_plugins)
endfunction()

vn_add_bench(bench_host host/host_throughput.cpp host/checkpoint_memory.cpp)

add_subdirectory(agents)
add_subdirectory(buffers)
add_subdirectory(envs)
