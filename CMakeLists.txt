cmake_minimum_required(VERSION 3.25)
project(smoothbench VERSION 0.1.0 LANGUAGES CXX)

# smoothbench: a benchmarking harness for smooth UAV path planning (Cao et al., Mathematics 2025).
# One library target per top-level folder:
#   smoothbench_solvers   (solvers/)   geometry, path, problem, solver interface, composite method
#   smoothbench_baselines (baselines/) the compared methods, one file each, plus the solver list
#   smoothbench_bench     (bench/)     scenarios, metrics, runner, reporter; the `smoothbench` CLI

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SMOOTHBENCH_WERROR "Treat warnings as errors" OFF)
option(SMOOTHBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SMOOTHBENCH_BUILD_MICROBENCHMARKS "Build the Google Benchmark microbenchmarks" ON)

add_library(smoothbench_warnings INTERFACE)
target_compile_options(smoothbench_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(SMOOTHBENCH_WERROR)
  target_compile_options(smoothbench_warnings INTERFACE -Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 QUIET CONFIG)
# NLopt ships a C config (NLopt::nlopt) and a C++ one (NLopt::nlopt_cxx); we want the C++ one.
find_package(nlopt_cxx CONFIG QUIET)
if(TARGET NLopt::nlopt_cxx)
  set(SMOOTHBENCH_NLOPT_TARGET NLopt::nlopt_cxx)
else()
  find_package(NLopt REQUIRED)
  set(SMOOTHBENCH_NLOPT_TARGET NLopt::nlopt)
endif()
# Ipopt 3.11 (Debian 12) has no CMake config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# OMPL defines variables only. Its OMPL_LIBRARIES names Boost .so files that need extra -dev
# packages, so link libompl.so directly (see docs in README, "Dependencies").
find_package(ompl CONFIG REQUIRED)
find_library(SMOOTHBENCH_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIR} REQUIRED)
add_library(smoothbench_ompl INTERFACE)
target_include_directories(smoothbench_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(smoothbench_ompl INTERFACE ${SMOOTHBENCH_OMPL_LIBRARY} Eigen3::Eigen)

add_subdirectory(solvers)
add_subdirectory(baselines)
add_subdirectory(bench)

if(SMOOTHBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
