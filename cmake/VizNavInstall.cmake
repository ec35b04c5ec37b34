# The installed SDK: cmake --install build --prefix P gives P/bin/{vnhost,vn-conform}, the
# shipped plugins in P/lib/viznav/plugins, the headers in P/include/vn, the SDK libraries,
# a CMake package, and the example plugins in P/share/viznav/examples (the guide builds
# one from there), so that an outside project can write
#   find_package(VizNav REQUIRED)
#   vn_add_plugin(my_reward reward my_reward.cpp)
include(CMakePackageConfigHelpers)

set(VN_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/VizNav)

# The headers (vn/ with the compact transition store, vn/nn/ the NN toolkit) and the
# libraries: plugin_api (every plugin), hosting (programs that load plugins), nn (agents).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/plugin_api/include/vn
                  ${PROJECT_SOURCE_DIR}/libs/nn/include/vn
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set_target_properties(vn_plugin_api PROPERTIES EXPORT_NAME plugin_api)
set_target_properties(vn_hosting PROPERTIES EXPORT_NAME hosting)
set_target_properties(vn_nn PROPERTIES EXPORT_NAME nn)
install(TARGETS vn_plugin_api vn_hosting vn_nn EXPORT VizNavTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT VizNavTargets NAMESPACE VizNav:: DESTINATION ${VN_CMAKE_INSTALL_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/VizNavConfig.cmake.in
  ${PROJECT_BINARY_DIR}/VizNavConfig.cmake INSTALL_DESTINATION ${VN_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/VizNavConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/VizNavConfig.cmake ${PROJECT_BINARY_DIR}/VizNavConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/VizNavPlugin.cmake
        DESTINATION ${VN_CMAKE_INSTALL_DIR})

# The examples docs/writing-a-plugin.md starts from: complete plugin projects to copy.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/viznav/examples)
