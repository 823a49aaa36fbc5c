# Scenario files (data/README.md), the corpus of a run and its version, generated families.
smoothbench_library(smoothbench_scenario bench/scenario
  SOURCES corpus.cpp scenario_generator.cpp scenario_loader.cpp scenario_writer.cpp
  PUBLIC_DEPS smoothbench_io)
