# The paper's claims as data (data/claims.json): predicates over paired result rows of one
# scenario, evaluated per scenario and summarized per corpus family with Wilson intervals.
smoothbench_library(smoothbench_claims bench/claims
  SOURCES claim_definition.cpp claim_evaluation.cpp claim_summary.cpp wilson_interval.cpp
  PUBLIC_DEPS smoothbench_results
  PRIVATE_DEPS fmt::fmt)
