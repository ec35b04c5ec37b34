find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(fixtures)

# Shared by the test programs: loading the real plugins as vnhost does.
add_library(vn_test_support INTERFACE)
target_include_directories(vn_test_support INTERFACE support)
target_link_libraries(vn_test_support INTERFACE vnhost_core GTest::gtest_main)
target_compile_definitions(vn_test_support INTERFACE
  VN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VN_FIXTURE_DIR="${VN_FIXTURE_DIR}")

# vn_add_test(NAME SOURCES...): a gtest program that runs after the plugins are built. Its
# tests are labelled with the folder under tests/ that holds its first source (unit, e2e,
# libs, plugins), so that a test preset can pick folders (ctest -L, -LE).
function(vn_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE vn_test_support)
  add_dependencies(${name} vn_plugins vn_test_fixtures)
  get_filename_component(first ${ARGV1} ABSOLUTE)
  file(RELATIVE_PATH first ${PROJECT_SOURCE_DIR}/tests ${first})
  string(REGEX REPLACE "/.*" "" folder ${first})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder})
endfunction()

# vn_start_first(TEST SECONDS...): these gtest tests of this folder start before the rest.
# ctest -j starts tests in descending COST, known on a fresh build only from here (later
# runs keep their own measures in Testing/Temporary/CTestCostData.txt); without it ctest
# starts them in the order declared, and the eight-minute vision test ran last, alone on
# one core, for the minutes the other had nothing left to do. SECONDS: as measured here;
# ctest says nothing of a name no test has, so a test here fails on one: rename it with the test.
function(vn_start_first)
  set(script "")
  set(names "")
  while(ARGN)
    list(POP_FRONT ARGN test seconds)
    string(APPEND script "set_tests_properties([==[${test}]==] PROPERTIES COST ${seconds})\n")
    list(APPEND names ${test})
  endwhile()
  set(file ${CMAKE_CURRENT_BINARY_DIR}/start_first.cmake)
  file(WRITE ${file} "${script}")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${file})
  list(JOIN names "," names)
  add_test(NAME tests.start_first_are_tests
           COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DTESTS=${names}
                   -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/start_first_are_tests.cmake
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endfunction()

# The SDK and the host.
vn_add_test(unit_tests
  unit/rng_test.cpp unit/params_test.cpp unit/config_test.cpp unit/exploration_test.cpp
  unit/trainer_test.cpp unit/plugin_loader_test.cpp unit/sweep_test.cpp unit/file_writes_test.cpp
  unit/checkpoint_io_test.cpp unit/checkpoint_test.cpp unit/transition_store_test.cpp unit/error_text_test.cpp
  unit/tensorboard_test.cpp unit/settings_test.cpp)
vn_add_test(plot_tests unit/plot_test.cpp)

# End to end: the vnhost executable as a user runs it, good input and bad. The sanitize
# preset leaves them (and the SDK test below) to the release build: they run the same code
# through vnhost, and building and running them again under ASan would double CI's time.
option(VN_E2E_TESTS "Build the e2e tests and the SDK test" ON)
if(VN_E2E_TESTS)
vn_add_test(e2e_tests e2e/run_test.cpp e2e/bad_input_test.cpp e2e/cli_test.cpp e2e/resume_test.cpp
  e2e/sweep_test.cpp e2e/pictures_test.cpp e2e/paper_configs_test.cpp e2e/plugins_show_test.cpp
  e2e/run_folder_test.cpp e2e/non_finite_test.cpp e2e/vision_learning_test.cpp e2e/run_vnhost.cpp)
target_include_directories(e2e_tests PRIVATE e2e)
target_link_libraries(e2e_tests PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(e2e_tests PRIVATE VNHOST="$<TARGET_FILE:vnhost>" VN_CONFORM="$<TARGET_FILE:vn-conform>")
add_dependencies(e2e_tests vnhost vn-conform)
vn_start_first(VisionLearning.TD3OnTheCameraFliesRoundTheHouseInTheWayOnUnseenWorlds 490
               Quickstart.TheDroneLearnsToReachTheDestination 136)
endif()

# The conformance suite on every shipped plugin and on broken ones.
add_subdirectory(conformance)

# The libraries the plugins share, one folder each as under libs/.
add_subdirectory(libs)

# What is special to each shipped plugin, one folder per kind.
add_subdirectory(plugins/envs)
add_subdirectory(plugins/agents)
add_subdirectory(plugins/buffers)
add_subdirectory(plugins/rewards)

# Fuzz targets over a config with --set, a checkpoint, a plugin file.
add_subdirectory(fuzz)

# The SDK: a plugin built outside the tree against the installed SDK, used by the
# installed vnhost.
if(VN_E2E_TESTS)
  add_test(NAME sdk.out_of_tree_plugin
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sdk/out_of_tree.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(sdk.out_of_tree_plugin PROPERTIES TIMEOUT 300)
endif()

# The viznav Python module, as a Python user meets it: pytest over the module in the build
# tree, with the real plugins and the vnhost it is compared with. One test per file.
if(VN_PYTHON)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file ${python_tests})
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.${name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;VNHOST=$<TARGET_FILE:vnhost>;VN_FIXTURE_DIR=${VN_FIXTURE_DIR}")
  endforeach()
endif()
