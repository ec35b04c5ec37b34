# The viznav Python module: _viznav (pybind11 over the host's experiment code) and the
# viznav package round it, laid out in the build tree as installed, so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import viznav"
# works after `make build`, and `cmake --install` puts it where Debian's python3 finds it.
# (Python3 and pybind11 are found at the top, for the tests as well.)

set(VN_PYTHON_OUTPUT_DIR ${PROJECT_BINARY_DIR}/python/viznav)
# NO_EXTRAS: no link-time optimisation (minutes of linking on 2 cores for nothing measurable:
# the time is in the plugins, which are built as they always are).
pybind11_add_module(_viznav MODULE NO_EXTRAS src/module.cpp)
target_link_libraries(_viznav PRIVATE vnhost_core)
set_target_properties(_viznav PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${VN_PYTHON_OUTPUT_DIR})
add_dependencies(_viznav vn_plugins)

set(package_files __init__.py spaces.py)
foreach(file ${package_files})
  configure_file(viznav/${file} ${VN_PYTHON_OUTPUT_DIR}/${file} COPYONLY)
endforeach()

# Where Debian's python3 looks: /usr/lib/python3/dist-packages for the system's packages,
# <prefix>/lib/python3.X/dist-packages for any other prefix (/usr/local, a home folder).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_python_dir lib/python3/dist-packages)
else()
  set(default_python_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(VN_PYTHON_INSTALL_DIR ${default_python_dir} CACHE STRING "where cmake --install puts the viznav package")
install(TARGETS _viznav LIBRARY DESTINATION ${VN_PYTHON_INSTALL_DIR}/viznav)
list(TRANSFORM package_files PREPEND viznav/)
install(FILES ${package_files} DESTINATION ${VN_PYTHON_INSTALL_DIR}/viznav)
