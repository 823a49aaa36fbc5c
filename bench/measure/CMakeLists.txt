# What the harness measures on every path, the same way for every solver.
smoothbench_library(smoothbench_measure bench/measure
  SOURCES constraint_check.cpp discrete_curvature.cpp metrics.cpp
  PUBLIC_DEPS smoothbench_solvers)
