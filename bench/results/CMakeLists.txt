# Result rows and run headers, their columns, results.csv/results.json, compare, merge, shards.
smoothbench_library(smoothbench_results bench/results
  SOURCES json_writer.cpp result_columns.cpp result_compare.cpp result_merge.cpp results_io.cpp
          shard.cpp
  PUBLIC_DEPS smoothbench_io smoothbench_measure)
