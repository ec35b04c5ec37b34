# Run by the test vn_start_first adds: each name given a COST is a test ctest knows, since
# ctest ignores the COST of a name no test has, and a renamed test would lose its start.
# -DCTEST=<ctest> -DTESTS=<name,name...>, run in the build folder.
execute_process(COMMAND ${CTEST} -N OUTPUT_VARIABLE listed RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "ctest -N failed (${code}): ${listed}")
endif()
string(REPLACE "," ";" tests "${TESTS}")
foreach(test IN LISTS tests)
  string(FIND "${listed}" ": ${test}\n" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "vn_start_first names ${test}, which is no test: rename it in tests/CMakeLists.txt with the test")
  endif()
endforeach()
message(STATUS "tests started first, each a test: ${TESTS}")
