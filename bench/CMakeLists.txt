# The harness: scenario loading, metrics, runner, reporter, CLI and microbenchmarks.
# Stands on smoothbench_solvers; never includes baselines/ (executables link the solver list).
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER BENCH_SOURCES EXCLUDE REGEX "/(main|microbench_[a-z0-9_]+)\\.cpp$")
add_library(smoothbench_bench STATIC ${BENCH_SOURCES})
target_link_libraries(smoothbench_bench
  PUBLIC smoothbench_solvers nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE smoothbench_warnings)
if(TARGET CLI11::CLI11)
  target_link_libraries(smoothbench_bench PUBLIC CLI11::CLI11)
endif()
target_compile_definitions(smoothbench_bench PRIVATE
  SMOOTHBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SMOOTHBENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  SMOOTHBENCH_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")

add_executable(smoothbench main.cpp)
target_link_libraries(smoothbench PRIVATE smoothbench_bench smoothbench_baselines smoothbench_warnings)

if(SMOOTHBENCH_BUILD_MICROBENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB MICROBENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/microbench_*.cpp)
  if(MICROBENCH_SOURCES)
    add_executable(smoothbench_microbench ${MICROBENCH_SOURCES})
    target_link_libraries(smoothbench_microbench PRIVATE
      smoothbench_bench smoothbench_baselines benchmark::benchmark_main smoothbench_warnings)
  endif()
endif()
