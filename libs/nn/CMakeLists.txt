# vn_nn: the neural-network toolkit the agent plugins share (layers with hand-written
# backward passes, the multi-stream network of Figure 5, Adam, target updates,
# checkpoints). A static library linked into each agent plugin; its headers are
# include/vn/nn/ so it can be installed with the SDK.
find_package(OpenMP REQUIRED)

add_library(vn_nn STATIC
  src/parallel.cpp src/linear.cpp src/activations.cpp src/conv2d.cpp src/tiled_product.cpp src/sequential.cpp
  src/concat_linear.cpp src/multi_stream.cpp src/init.cpp src/adam.cpp src/polyak.cpp src/serialize.cpp)
add_library(VizNav::nn ALIAS vn_nn)
target_include_directories(vn_nn PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vn_nn PUBLIC VizNav::plugin_api OpenMP::OpenMP_CXX)
# Part of the interface, so every file that includes the toolkit sees the same Eigen:
# products run single-threaded inside the toolkit's own thread split (parallel.hpp), and
# pack into stack buffers of up to 1 MiB instead of allocating on every call.
target_compile_definitions(vn_nn PUBLIC EIGEN_DONT_PARALLELIZE EIGEN_STACK_ALLOCATION_LIMIT=1048576)
set_target_properties(vn_nn PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
