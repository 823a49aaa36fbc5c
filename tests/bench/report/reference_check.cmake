# Regression check against the committed reference: runs the default corpus (quality only, no
# timing) with its report, and compares it with reports/reference/ using
#   smoothbench compare --all-columns --report
# i.e. every column of results.json except the timing ones (numbers within 1e-6 relative, same
# statuses, no missing rows), and report.md and the report's CSV files with the run header and
# timing left out (bench/report/report_compare.hpp). Regenerate the reference on purpose with
#   ./build/release/bench/smoothbench run --out reports/reference
# Invoked by ctest with -DCLI=<smoothbench> -DSOURCE=<source dir> -DOUT=<scratch dir>, and
# -DCOMPARE=OFF under the sanitizers: there the run itself is the test (a sanitizer report aborts
# it), since the solvers' wall-clock limits (max_time_s, 60 s) turn slow instrumented solves into
# time_limit rows; the comparison with the reference is the Release build's.
#
# Under the sanitizers the iterative baselines also get small iteration budgets on their scenario
# rows (deterministic, unlike their wall-clock limits; table rows keep their tables'):
# instrumented, their full runs (exact-bending on the RRT* chain paper-fig13, bounded-curvature on
# corpus-deg20, the fig14 chains) took 178 s of CPU, 29 s with these budgets, for code paths the
# first iterations already cover. About half of those rows then end iteration_limit, which this
# run does not judge; the others are still ok and measured (on 2026-12-24: exact-bending 20 ok of
# 26, exact-length 11 of 26, bounded-curvature 33 of 53).
file(REMOVE_RECURSE "${OUT}")
set(budgets)
if(DEFINED COMPARE AND NOT COMPARE)
  set(budgets --set exact-bending.max_evaluations=200 --set exact-length.max_iterations=20
              --set bounded-curvature.max_iterations=30
              --set bounded-curvature.max_exchange_rounds=3)
endif()
execute_process(
  COMMAND "${CLI}" run --corpus "${SOURCE}/data/scenarios" --tables "${SOURCE}/data/tables"
          --repetitions 0 --jobs 2 ${budgets} --out "${OUT}"
  RESULT_VARIABLE run_status)
if(NOT run_status EQUAL 0)
  message(FATAL_ERROR "smoothbench run exited with ${run_status}")
endif()
if(DEFINED COMPARE AND NOT COMPARE)
  # A sanitizer report in an isolated worker ends that worker (exit code 1): its row is
  # `crashed`, and the run goes on. None may be.
  file(READ "${OUT}/results.csv" rows)
  if(rows MATCHES ",(crashed|memory_limit|internal_error),")
    message(FATAL_ERROR "a row of the default corpus is ${CMAKE_MATCH_1} under the sanitizers "
                        "(see ${OUT}/results.csv and the worker's report above)")
  endif()
  return()
endif()
execute_process(
  COMMAND "${CLI}" compare --all-columns --report "${SOURCE}/reports/reference" "${OUT}"
  RESULT_VARIABLE compare_status)
if(NOT compare_status EQUAL 0)
  message(FATAL_ERROR "the default corpus no longer matches reports/reference (compare exited "
                      "with ${compare_status}; see the list above); if the change is intended, "
                      "regenerate the reference")
endif()
