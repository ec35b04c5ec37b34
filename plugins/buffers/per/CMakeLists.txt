vn_add_plugin(per buffer per.cpp)
# The sum tree and the importance weights on their own, header-only, for the tests and
# benchmarks of their parts; nothing outside this folder includes them otherwise.
add_library(vn_per_parts INTERFACE)
target_include_directories(vn_per_parts INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
