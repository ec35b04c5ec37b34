cmake_minimum_required(VERSION 3.25)
project(VizNav VERSION 0.3.0 DESCRIPTION "Vision-based drone navigation with off-policy deep RL"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # SDK libraries are linked into plugin .so files
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Binaries run where they are built; a portable package turns this off.
option(VN_NATIVE "Tune for this machine's CPU (-march=native)" ON)
option(VN_BUILD_TESTS "Build the test suite" ON)
option(VN_BUILD_BENCH "Build the benchmarks" ON)
option(VN_PYTHON "Build the viznav Python module (python3-dev, pybind11-dev) and its tests" ON)

find_program(CCACHE ccache)
if(CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE})
endif()

# Every dependency is a Debian package (scripts/install-deps.sh holds the list).
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Bullet in double precision (see libs/uav/CMakeLists.txt).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl glesv2)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# XXH3, the checkpoints' hash (vn/checkpoint_io.hpp). The prefix names the imported target,
# PkgConfig::xxhash, which the installed SDK's package finds under the same name.
pkg_check_modules(xxhash REQUIRED IMPORTED_TARGET libxxhash)

# The build tree is laid out like the install tree, so vnhost finds the shipped
# plugins the same way in both: <bin>/../lib/viznav/plugins.
include(GNUInstallDirs)
# Not CMAKE_INSTALL_LIBDIR: that becomes lib/<multiarch> under /usr, and vnhost looks
# for its plugins at <bin>/../lib/viznav/plugins wherever it is installed.
set(VN_PLUGIN_INSTALL_DIR lib/viznav/plugins)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(VN_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/${VN_PLUGIN_INSTALL_DIR})

include(cmake/VizNavPlugin.cmake)

add_subdirectory(plugin_api)
add_subdirectory(libs)
add_subdirectory(host)
add_subdirectory(plugins)
if(VN_PYTHON)
  # Debian's python3 is the one meant (its numpy, pytest and torch are Debian packages), not
  # another found first on PATH.
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 REQUIRED CONFIG)
  add_subdirectory(python)
endif()
# Everything the shipped plugins are: what tests and benchmarks need built.
get_property(VN_SHIPPED_PLUGINS GLOBAL PROPERTY VN_PLUGIN_TARGETS)
add_custom_target(vn_plugins DEPENDS ${VN_SHIPPED_PLUGINS})

include(cmake/VizNavInstall.cmake)

if(VN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
