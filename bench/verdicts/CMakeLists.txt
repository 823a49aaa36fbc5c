# The verdicts of a run across solvers (definitions in each header): which rows are compared,
# paired outcomes, ranks and the win matrix, performance profiles, paired tests, and the
# distributions over trials. Pure functions of result rows; the report renders them.
smoothbench_library(smoothbench_verdicts bench/verdicts
  SOURCES compared_rows.cpp distribution.cpp pair_outcome.cpp paired_tests.cpp
          performance_profile.cpp ranking.cpp signed_rank.cpp
  PUBLIC_DEPS smoothbench_tables smoothbench_claims)
