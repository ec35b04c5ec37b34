# The SDK: the public headers every plugin includes and a small support library.
add_library(vn_plugin_api STATIC src/params.cpp src/transition_store.cpp src/checkpoint_io.cpp)
add_library(VizNav::plugin_api ALIAS vn_plugin_api)
target_include_directories(vn_plugin_api PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vn_plugin_api PUBLIC Eigen3::Eigen Boost::headers)
# Checkpoints' hash; not in the headers, but a static library's dependencies are its users'.
target_link_libraries(vn_plugin_api PRIVATE PkgConfig::xxhash)
target_compile_features(vn_plugin_api PUBLIC cxx_std_20)
# Linked into every plugin: hidden, so plugins never export the SDK's symbols or bind to
# another plugin's copy of them.
set_target_properties(vn_plugin_api PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
if(VN_NATIVE)
  # Part of the interface: host and plugins must agree on Eigen's alignment (see Descriptor).
  target_compile_options(vn_plugin_api PUBLIC -march=native)
endif()

# Hosting plugins: loading them and reading their params from YAML. For programs that host
# plugins (vnhost, vn-conform), not for plugins.
add_library(vn_hosting STATIC src/loader.cpp src/params_yaml.cpp)
add_library(VizNav::hosting ALIAS vn_hosting)
target_link_libraries(vn_hosting PUBLIC vn_plugin_api yaml-cpp Boost::filesystem ${CMAKE_DL_LIBS})

# The program that loads a plugin in a process of its own before the host loads it (loader.cpp,
# probe_load), in lib/viznav beside the plugins folder, in the build tree as installed. The
# hosting library looks for it there from the binary it is linked into, or else where it was
# installed.
set(VN_LOAD_PROBE_DIR lib/viznav)
add_executable(vn-load-probe load_probe/main.cpp)
target_link_libraries(vn-load-probe PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(vn-load-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${VN_LOAD_PROBE_DIR})
install(TARGETS vn-load-probe RUNTIME DESTINATION ${VN_LOAD_PROBE_DIR})
target_compile_definitions(vn_hosting PRIVATE
  VN_LOAD_PROBE_INSTALLED_DIR="${CMAKE_INSTALL_PREFIX}/${VN_LOAD_PROBE_DIR}")
add_dependencies(vn_hosting vn-load-probe)

add_subdirectory(conform)
