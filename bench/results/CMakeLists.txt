# Result rows and run headers, the results schema (one table of columns), results.csv and
# results.json, compare, merge, shards.
smoothbench_library(smoothbench_results bench/results
  SOURCES feasibility.cpp result_compare.cpp result_merge.cpp result_schema.cpp results_io.cpp
          shard.cpp
  PUBLIC_DEPS smoothbench_io smoothbench_measure)
