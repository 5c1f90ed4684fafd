find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# Every tests/<layer>/test_*.cpp mirrors one file of src/<layer>/ and joins one test binary.
file(GLOB_RECURSE JUMPSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(jumpsim_tests ${JUMPSIM_TEST_SOURCES})
# Each test file keeps its helpers in an anonymous namespace (paper_model, Row, feet_params, ...):
# in a unity build (scripts/sanitize.sh) they would collide, so the tests compile file by file.
set_target_properties(jumpsim_tests PROPERTIES UNITY_BUILD OFF)
target_link_libraries(jumpsim_tests PRIVATE jumpsim_cli GTest::gtest_main jumpsim_warnings)
target_include_directories(jumpsim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src/sim/steppers)
target_compile_definitions(jumpsim_tests PRIVATE
  JUMPSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  JUMPSIM_BIN="$<TARGET_FILE:jumpsim>")
add_dependencies(jumpsim_tests jumpsim)
# The test binary links the layers' ordinary code (their objects are fat): an LTO link of it costs
# about 13 s of CPU and buys the tests nothing, since the same source gives the same bits either way
# (the CLI tests drive the optimised executable).
if(JUMPSIM_LTO)
  target_link_options(jumpsim_tests PRIVATE -fno-lto)
endif()
# The headers nearly every test file includes, parsed once instead of once a file (JUMPSIM_PCH, the
# top CMakeLists.txt; about a third of a test file's compile time).
if(JUMPSIM_PCH)
  target_precompile_headers(jumpsim_tests PRIVATE <gtest/gtest.h> <Eigen/Core> <Eigen/LU>
    <nlohmann/json.hpp> <fmt/format.h> <algorithm> <cmath> <filesystem> <fstream> <random>
    <sstream> <string> <vector>)
endif()
gtest_discover_tests(jumpsim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Extra test registrations (scripts, CLI end-to-end) live in tests/*.cmake.
file(GLOB_RECURSE JUMPSIM_TEST_CMAKE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${JUMPSIM_TEST_CMAKE})
  include(${f})
endforeach()

# The longest tests first (COST; ctest -j orders by it until it has timed a run of its own, and a
# clean clone has none), so that none of them starts last and runs alone: seconds measured on a
# 2-core machine, a scheduling hint only. The GoogleTest cases exist only once ctest has listed
# the binary: their costs are in a file that ctest reads after that list.
set(JUMPSIM_TEST_COSTS
  plots 75 scripts.test_cluster 45 figure_text 20 player 12 python.test_stubs 8
  RunOutputs.AFailedPlotIsExitSixAndQuietPrintsNothing 12)
if(JUMPSIM_SANITIZE)
  list(APPEND JUMPSIM_TEST_COSTS python.test_config 32 CrouchCheckpoint.ContinuedRunIsTheFullRunByteForByte 30
       python.test_sweep 15 python.test_search 5 python.test_run 4 LongRuns.AThousandSecondsEndUpright 4)
endif()
set(costs "")
while(JUMPSIM_TEST_COSTS)
  list(POP_FRONT JUMPSIM_TEST_COSTS name cost)
  if(TEST ${name})
    set_tests_properties(${name} PROPERTIES COST ${cost})
  else()  # a GoogleTest case (ctest passes over a name that this build does not have)
    string(APPEND costs "set_tests_properties(\"${name}\" PROPERTIES COST ${cost})\n")
  endif()
endwhile()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/jumpsim_test_costs.cmake "${costs}")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_BINARY_DIR}/jumpsim_test_costs.cmake)
