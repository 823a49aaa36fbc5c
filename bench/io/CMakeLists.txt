# Text forms and files: JSON reading (path-tracking cursor) and writing conventions, the JSON form
# of paths and of the solver interface's values, CSV, the median and its confidence interval, atomic writes, SHA-256, the
# source tree's data.
smoothbench_library(smoothbench_io bench/io
  SOURCES atomic_write.cpp csv.cpp json_output.cpp json_reader.cpp median.cpp median_interval.cpp path_json.cpp
          output_directory.cpp sha256.cpp solver_json.cpp source_tree.cpp
  PUBLIC_DEPS smoothbench_solvers nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE_DEPS smoothbench_build_info)
