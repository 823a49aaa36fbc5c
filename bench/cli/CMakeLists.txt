# The `smoothbench` command line: one file per subcommand (commands.hpp, bench_commands.hpp). The
# subcommands are a library, so that the Python module (bench/python) runs the same commands in
# its own process; the executable is main.cpp.
smoothbench_library(smoothbench_cli bench/cli
  SOURCES
    command_compare.cpp
    command_export.cpp
    command_generate.cpp
    command_list.cpp
    command_measure.cpp
    command_merge.cpp
    command_report.cpp
    command_run.cpp
    command_solve.cpp
    commands.cpp
    progress_line.cpp
    run_output.cpp
    solve_scenario.cpp
    solver_options.cpp
  PUBLIC_DEPS
    smoothbench_run smoothbench_report smoothbench_scenario smoothbench_external
    smoothbench_export
  PRIVATE_DEPS
    smoothbench_baselines smoothbench_build_info fmt::fmt)
if(TARGET CLI11::CLI11)
  target_link_libraries(smoothbench_cli PUBLIC CLI11::CLI11)
endif()

add_executable(smoothbench main.cpp)
target_link_libraries(smoothbench PRIVATE smoothbench_cli smoothbench_build_info smoothbench_warnings)
# Keep the documented location build/<preset>/bench/smoothbench.
set_target_properties(smoothbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
