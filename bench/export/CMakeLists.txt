# Result sets in other tools' formats: OMPL's benchmark log and the SQLite database that
# ompl_benchmark_statistics makes of it (Planner Arena).
smoothbench_library(smoothbench_export bench/export
  SOURCES ompl_benchmark.cpp ompl_database.cpp
  PUBLIC_DEPS smoothbench_results
  PRIVATE_DEPS SQLite::SQLite3 fmt::fmt)
