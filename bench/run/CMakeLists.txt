# The runner: work list, quality pass (a solve measured into a row), timing pass, run header.
find_package(Threads REQUIRED)
find_package(benchmark REQUIRED)  # benchmark::DoNotOptimize in the timing loop
smoothbench_library(smoothbench_run bench/run
  SOURCES measure_result.cpp param_overrides.cpp quality_pass.cpp run_header.cpp run_journal.cpp
          runner.cpp timing_pass.cpp work_list.cpp worker_pool.cpp
  PUBLIC_DEPS smoothbench_tables smoothbench_measure smoothbench_plan
  PRIVATE_DEPS smoothbench_build_info benchmark::benchmark Threads::Threads)
