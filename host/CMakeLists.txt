# vnhost: the library the tests and benchmarks use, and the executable.
add_library(vnhost_core STATIC
  config.cpp settings.cpp experiment.cpp exploration.cpp trainer.cpp checkpoint.cpp
  run_files.cpp file_writes.cpp console.cpp run_command.cpp plugins_command.cpp plugin_contract.cpp figure.cpp
  plot.cpp sweep.cpp sweep_runner.cpp report.cpp statistics.cpp sweep_command.cpp
  pictures.cpp trajectories.cpp episode_video.cpp picture_commands.cpp)
target_include_directories(vnhost_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vnhost_core PUBLIC
  VizNav::hosting yaml-cpp spdlog::spdlog fmt::fmt opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
target_link_libraries(vnhost_core PRIVATE nlohmann_json::nlohmann_json)

# Sweeps over the ranks of mpirun when Open MPI is there; without it sweeps run locally.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_sources(vnhost_core PRIVATE mpi_sweep.cpp)
  target_link_libraries(vnhost_core PUBLIC MPI::MPI_CXX)
else()
  target_sources(vnhost_core PRIVATE no_mpi_sweep.cpp)
endif()

add_executable(vnhost main.cpp)
target_link_libraries(vnhost PRIVATE vnhost_core CLI11::CLI11)
install(TARGETS vnhost RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
