# The `smoothbench` command line: one file per subcommand (commands.hpp, bench_commands.hpp).
add_executable(smoothbench
  command_compare.cpp
  command_generate.cpp
  command_list.cpp
  command_measure.cpp
  command_merge.cpp
  command_report.cpp
  command_run.cpp
  command_solve.cpp
  commands.cpp
  main.cpp
  progress_line.cpp
  run_output.cpp
  solver_options.cpp)
smoothbench_expose(smoothbench PRIVATE bench/cli)
target_link_libraries(smoothbench PRIVATE
  smoothbench_run smoothbench_report smoothbench_scenario smoothbench_external smoothbench_baselines
  smoothbench_build_info fmt::fmt smoothbench_warnings)
if(TARGET CLI11::CLI11)
  target_link_libraries(smoothbench PRIVATE CLI11::CLI11)
endif()
# Keep the documented location build/<preset>/bench/smoothbench.
set_target_properties(smoothbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
