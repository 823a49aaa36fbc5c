# The runner: work list, quality pass (metrics), timing pass, run header.
find_package(Threads REQUIRED)
smoothbench_library(smoothbench_run bench/run
  SOURCES run_header.cpp runner.cpp
  PUBLIC_DEPS smoothbench_tables smoothbench_measure
  PRIVATE_DEPS smoothbench_build_info Threads::Threads)
