# External solvers: executables in any language registered by a manifest, spoken to in JSON Lines
# (a child process with pipes), answering like any Solver.
smoothbench_library(smoothbench_external bench/external
  SOURCES child_process.cpp external_manifest.cpp external_protocol.cpp external_solver.cpp
  PUBLIC_DEPS smoothbench_scenario
  PRIVATE_DEPS fmt::fmt)
