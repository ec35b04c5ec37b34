# Fuzz targets: LLVMFuzzerTestOneInput over what a user hands vnhost — a config with its
# --set values, a checkpoint.bin, a plugin .so. Each is linked to driver.cpp (g++ has no
# libFuzzer) and is a test: replay its corpus, tests/fuzz/<target>/ with regressions/, then
# mutate it for VN_FUZZ_SECONDS. With VN_LIBFUZZER (clang), they link to libFuzzer and are
# no tests: run them by hand (tests/fuzz/README.md).
set(VN_FUZZ_SECONDS 0 CACHE STRING "Seconds each fuzz test mutates its corpus after replaying it; 0: replay only")
option(VN_LIBFUZZER "Link the fuzz targets to libFuzzer (clang's -fsanitize=fuzzer) instead of driver.cpp" OFF)

# vn_add_fuzz_target(NAME LIBS... [CORPUS extra files...] [ARGS driver options...]):
# fuzz_NAME from NAME_target.cpp, and the test fuzz.NAME.
function(vn_add_fuzz_target name)
  cmake_parse_arguments(arg "" "" "LIBS;CORPUS;ARGS" ${ARGN})
  add_executable(fuzz_${name} ${name}_target.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${arg_LIBS})
  target_compile_definitions(fuzz_${name} PRIVATE VN_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  if(VN_LIBFUZZER)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    return()
  endif()
  target_sources(fuzz_${name} PRIVATE driver.cpp)
  add_test(NAME fuzz.${name}
           COMMAND fuzz_${name} --seconds ${VN_FUZZ_SECONDS} --crash-dir ${CMAKE_CURRENT_BINARY_DIR} ${arg_ARGS}
                   ${CMAKE_CURRENT_SOURCE_DIR}/${name} ${arg_CORPUS})
  math(EXPR timeout "${VN_FUZZ_SECONDS} + 300")
  # COST: the seconds of mutation, so that ctest -j starts the fuzz tests first
  # (vn_start_first in tests/CMakeLists.txt says why).
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout} COST ${VN_FUZZ_SECONDS})
endfunction()

vn_add_fuzz_target(config LIBS vnhost_core ARGS --dict ${CMAKE_CURRENT_SOURCE_DIR}/config.dict)
add_dependencies(fuzz_config vn_plugins)

# The committed checkpoints are of the format they were written in; two written by this
# build's vnhost keep the fuzzer past the header checks whatever the format is now.
set(fresh ${CMAKE_CURRENT_BINARY_DIR}/fresh_checkpoints)
vn_add_fuzz_target(checkpoint LIBS vnhost_core
  CORPUS ${fresh}/td3_er/checkpoint.bin ${fresh}/ddpg_per/checkpoint.bin)
add_dependencies(fuzz_checkpoint vn_plugins vnhost)
if(NOT VN_LIBFUZZER)
  set(sets_ddpg_per --set agent.plugin=ddpg --set buffer.plugin=per)
  foreach(run_name td3_er ddpg_per)
    add_test(NAME fuzz.checkpoint.write_seed.${run_name}
             COMMAND vnhost run ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_run.yaml --overwrite
                     --set run.output=${fresh} --set run.name=${run_name} ${sets_${run_name}})
    set_tests_properties(fuzz.checkpoint.write_seed.${run_name} PROPERTIES
      LABELS fuzz FIXTURES_SETUP fuzz_checkpoint_seeds)
  endforeach()
  set_tests_properties(fuzz.checkpoint PROPERTIES FIXTURES_REQUIRED fuzz_checkpoint_seeds)
endif()

vn_add_fuzz_target(plugin_file LIBS VizNav::hosting)
