# Files (atomic writes, the source tree's data), SHA-256, and the JSON text form of paths.
smoothbench_library(smoothbench_io bench/io
  SOURCES atomic_write.cpp path_json.cpp sha256.cpp source_tree.cpp
  PUBLIC_DEPS smoothbench_solvers nlohmann_json::nlohmann_json
  PRIVATE_DEPS smoothbench_build_info)
