# vnhost: the library the tests and benchmarks use, and the executable.
add_library(vnhost_core STATIC
  config.cpp settings.cpp experiment.cpp exploration.cpp trainer.cpp
  run_files.cpp console.cpp run_command.cpp plugins_command.cpp)
target_include_directories(vnhost_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vnhost_core PUBLIC
  VizNav::hosting yaml-cpp spdlog::spdlog fmt::fmt)

add_executable(vnhost main.cpp)
target_link_libraries(vnhost PRIVATE vnhost_core CLI11::CLI11)
install(TARGETS vnhost RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
