# The harness, one static library per stage; links point downward only (README, "Layout"):
#   io  <-  measure, scenario  <-  results  <-  tables  <-  run, report  <-  cli, microbench
# (measure and io stand on solvers/ alone; results also needs measure's PathMetrics). No library
# here links baselines/: the executables do, and hand the runner a SolverRegistry.
add_subdirectory(io)
add_subdirectory(measure)
add_subdirectory(scenario)
add_subdirectory(results)
add_subdirectory(tables)
add_subdirectory(run)
add_subdirectory(report)
add_subdirectory(cli)
if(SMOOTHBENCH_BUILD_MICROBENCHMARKS)
  add_subdirectory(microbench)
endif()
