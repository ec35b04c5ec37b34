# vnhost: the library the tests and benchmarks use, and the executable. One folder per
# part of the host, so the folder says where a change goes:
#   cli/         main and one file per subcommand (plugins: plugins and plugins show)
#   experiment/  the config file, read once into a typed spec (settings, plugins, params), and
#                the plugins an experiment builds from it
#   train/       the training loop (Algorithm 1), exploration noise, the finite checks, and
#                RunObserver, what watches the loop
#   outputs/     what a run writes and reads back, each a RunObserver where it watches the
#                loop: CSV files, summary, console lines, checkpoints (and their cadence),
#                evaluation during training, trajectories, videos, TensorBoard events
#   sweep/       sweep files, running their runs (locally or over MPI), the report
#   figures/     the pictures: learning curves, camera frames, maps, flight paths
#   files/       checked writes, which every room that writes a file uses
# Headers are included by their room: #include "train/trainer.hpp". A room includes only the
# rooms after it in: cli -> sweep -> outputs -> train -> experiment, and outputs, sweep ->
# figures -> files; none includes one before it (docs/architecture.md draws it).
add_library(vnhost_core STATIC
  cli/run_command.cpp cli/eval_command.cpp cli/sweep_command.cpp cli/report_command.cpp
  cli/plot_command.cpp cli/snapshot_command.cpp cli/trajectories_command.cpp
  cli/plugins_command.cpp cli/plugin_contract.cpp
  experiment/config.cpp experiment/settings.cpp experiment/spec.cpp experiment/experiment.cpp
  experiment/frame_stack.cpp
  train/trainer.cpp train/exploration.cpp train/stop_request.cpp train/finite_checks.cpp
  outputs/run_files.cpp outputs/run_summary.cpp outputs/provenance.cpp outputs/console.cpp
  outputs/checkpoint.cpp outputs/periodic_checkpoint.cpp outputs/evaluation_during_training.cpp
  outputs/trajectories.cpp outputs/episode_video.cpp outputs/tensorboard.cpp
  files/file_writes.cpp
  sweep/sweep.cpp sweep/sweep_runner.cpp sweep/report.cpp sweep/statistics.cpp
  figures/figure.cpp figures/plot.cpp figures/pictures.cpp figures/flights.cpp)
target_include_directories(vnhost_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vnhost_core PUBLIC
  VizNav::hosting yaml-cpp spdlog::spdlog fmt::fmt opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
target_link_libraries(vnhost_core PRIVATE nlohmann_json::nlohmann_json PkgConfig::xxhash)

# Provenance (outputs/provenance.hpp): the version is project()'s, typed once; the source
# commit is found again at every build and recompiles one small file when it changes.
target_compile_definitions(vnhost_core PUBLIC VN_VERSION="${PROJECT_VERSION}")
set(source_commit_cpp ${CMAKE_CURRENT_BINARY_DIR}/source_commit.cpp)
add_custom_target(vn_source_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${source_commit_cpp}
          -P ${PROJECT_SOURCE_DIR}/cmake/source_commit.cmake
  BYPRODUCTS ${source_commit_cpp}
  COMMENT "the source tree's git commit")
target_sources(vnhost_core PRIVATE ${source_commit_cpp})
add_dependencies(vnhost_core vn_source_commit)

# Sweeps over the ranks of mpirun when Open MPI is there; without it sweeps run locally.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_sources(vnhost_core PRIVATE sweep/mpi_sweep.cpp)
  target_link_libraries(vnhost_core PUBLIC MPI::MPI_CXX)
else()
  target_sources(vnhost_core PRIVATE sweep/no_mpi_sweep.cpp)
endif()

add_executable(vnhost cli/main.cpp)
target_link_libraries(vnhost PRIVATE vnhost_core CLI11::CLI11)
install(TARGETS vnhost RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
