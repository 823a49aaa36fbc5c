# One GoogleTest executable per test file (tests/<area>/<name>_test.cpp), discovered by ctest.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The standard and third-party headers the test files share, parsed once: one precompiled header,
# built with the first test and reused by every other (the test files differ in no compile
# option). Parsing GoogleTest, Eigen and the standard library was about a third of the test
# build's compile time, which .ci/run pays twice (Release, then the sanitizers).
option(SMOOTHBENCH_TEST_PCH "Share one precompiled header among the test executables" ON)
set(test_pch_headers
  <algorithm> <array> <cmath> <cstdint> <filesystem> <fstream> <functional> <limits> <map>
  <numbers> <optional> <random> <set> <sstream> <string> <string_view> <utility> <variant>
  <vector> <Eigen/Dense> <fmt/format.h> <nlohmann/json.hpp> <gtest/gtest.h> <gmock/gmock.h>)
set(test_pch_owner "")
foreach(test_source ${TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  if(SMOOTHBENCH_TEST_PCH)
    if(test_pch_owner STREQUAL "")
      target_precompile_headers(${test_name} PRIVATE ${test_pch_headers})
      set(test_pch_owner ${test_name})
    else()
      target_precompile_headers(${test_name} REUSE_FROM ${test_pch_owner})
    endif()
  endif()
  target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Tests may reach every library, the baselines' own headers and the build facts.
  target_link_libraries(${test_name} PRIVATE
    smoothbench_run smoothbench_report smoothbench_scenario smoothbench_external smoothbench_export
    smoothbench_baselines smoothbench_baselines_internals smoothbench_build_info GTest::gtest_main GTest::gmock
    smoothbench_warnings ${SMOOTHBENCH_NLOPT_TARGET} PkgConfig::IPOPT smoothbench_ompl
    SQLite::SQLite3)
  target_compile_definitions(${test_name} PRIVATE
    SMOOTHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SMOOTHBENCH_CLI="$<TARGET_FILE:smoothbench>")
  add_dependencies(${test_name} smoothbench)
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()

# Rewriting the reporter's golden files is a deliberate, separate step (the test only compares):
#   cmake --build --preset release --target update-golden
add_executable(update_reporter_golden bench/report/update_reporter_golden.cpp)
target_include_directories(update_reporter_golden PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(update_reporter_golden PRIVATE smoothbench_report smoothbench_warnings)
target_compile_definitions(update_reporter_golden PRIVATE
  SMOOTHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_custom_target(update-golden COMMAND update_reporter_golden
  COMMENT "Rewriting tests/bench/report/golden/report/ (review the diff before committing)")

# The default corpus must still reproduce the committed reference: every column of the results
# (timing aside), report.md and the report's CSV files. Under the sanitizers (the fuzzers' build)
# the same run must finish without a report; its numbers are compared by the Release build only.
if(SMOOTHBENCH_BUILD_FUZZERS)
  set(reference_test ReferenceReport.DefaultCorpusRunsCleanUnderSanitizers)
  set(reference_compare OFF)
else()
  set(reference_test ReferenceReport.DefaultCorpusMatchesCommittedReference)
  set(reference_compare ON)
endif()
add_test(NAME ${reference_test}
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:smoothbench> -DSOURCE=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/reference-check -DCOMPARE=${reference_compare}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/bench/report/reference_check.cmake)
set_tests_properties(${reference_test} PROPERTIES TIMEOUT 600)

if(SMOOTHBENCH_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# The Python module's tests (tests/python, pytest), one ctest test per file, with the module of
# this build on PYTHONPATH and the executable they compare it with.
if(SMOOTHBENCH_PYTHON)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(python_test ${python_tests})
    get_filename_component(python_test_name ${python_test} NAME_WE)
    add_test(NAME Python.${python_test_name}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${python_test}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(Python.${python_test_name} PROPERTIES TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SMOOTHBENCH_CLI=$<TARGET_FILE:smoothbench>")
  endforeach()
  add_test(NAME Python.Tour
    COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/python/examples/tour.py
            --corpus ${PROJECT_SOURCE_DIR}/data/scenarios/paper-ex4.json
            --corpus ${PROJECT_SOURCE_DIR}/data/scenarios/paper-ex1.json
            --out ${CMAKE_CURRENT_BINARY_DIR}/python-tour
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(Python.Tour PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
endif()

# Every backticked repository path in the docs (*.md) exists (tests/docs/check_doc_paths.sh).
add_test(NAME Docs.BacktickedPathsExist
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_doc_paths.sh ${PROJECT_SOURCE_DIR})
