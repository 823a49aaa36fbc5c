# Google Benchmark microbenchmarks (smoothbench_microbench --benchmark_filter=...).
find_package(benchmark REQUIRED)
add_executable(smoothbench_microbench
  heap_peak.cpp
  microbench_bounded_curvature.cpp
  microbench_chain.cpp
  microbench_composite.cpp
  microbench_dubins.cpp
  microbench_metrics.cpp
  microbench_obstacles.cpp
  microbench_optim.cpp
  microbench_ph.cpp
  microbench_rrt.cpp)
target_link_libraries(smoothbench_microbench PRIVATE
  smoothbench_measure smoothbench_scenario smoothbench_plan smoothbench_baselines smoothbench_ompl
  benchmark::benchmark_main
  smoothbench_warnings)
set_target_properties(smoothbench_microbench PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
