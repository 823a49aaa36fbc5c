# Table definitions (data/tables/*.json): the paper's tables and sweeps as data.
smoothbench_library(smoothbench_tables bench/tables
  SOURCES table_definition.cpp
  PUBLIC_DEPS smoothbench_results)
