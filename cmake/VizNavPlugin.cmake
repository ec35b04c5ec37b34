# vn_add_plugin(NAME KIND SOURCES... [NO_INSTALL]): one plugin = one shared library.
#
# KIND is env, agent, buffer or reward. The CMake target is vn_<kind>_<name> (link more
# libraries to it, e.g. VizNav::nn); the library is named <kind>_<name>.so, which is how
# vnhost finds a plugin by name; only its descriptor is exported (hidden visibility).
# It is installed into the plugin folder unless NO_INSTALL (test fixtures). Used both in
# this tree and, through find_package(VizNav), by plugins built outside it.
#
# A project that sets no build type gets Release: CMake's default is no optimisation at
# all, and Eigen code at -O0 runs many times slower than the vnhost that loads it.
function(vn_add_plugin name kind)
  get_property(multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
  if(NOT CMAKE_BUILD_TYPE AND NOT multi_config)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type; vn_add_plugin's default is Release" FORCE)
    message(STATUS "vn_add_plugin: no CMAKE_BUILD_TYPE given, building Release")
  endif()
  cmake_parse_arguments(PARSE_ARGV 2 arg "NO_INSTALL" "" "")
  set(kinds env agent buffer reward)
  if(NOT kind IN_LIST kinds)
    message(FATAL_ERROR "vn_add_plugin(${name} ${kind} ...): KIND must be one of ${kinds}")
  endif()
  set(target vn_${kind}_${name})
  add_library(${target} MODULE ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${target} PRIVATE VizNav::plugin_api)
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME ${kind}_${name}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  set_property(GLOBAL APPEND PROPERTY VN_PLUGIN_TARGETS ${target})
  if(DEFINED VN_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${VN_PLUGIN_OUTPUT_DIR})
  endif()
  if(DEFINED VN_PLUGIN_INSTALL_DIR AND NOT arg_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION ${VN_PLUGIN_INSTALL_DIR})
  endif()
endfunction()
