# Regression check against the committed reference: runs the default corpus (quality only, no
# timing) with its report, and compares it with reports/reference/ using
#   smoothbench compare --all-columns --report
# i.e. every column of results.json except the timing ones (numbers within 1e-6 relative, same
# statuses, no missing rows), and report.md and the report's CSV files with the run header and
# timing left out (bench/report/report_compare.hpp). Regenerate the reference on purpose with
#   ./build/release/bench/smoothbench run --out reports/reference
# Invoked by ctest with -DCLI=<smoothbench> -DSOURCE=<source dir> -DOUT=<scratch dir>.
file(REMOVE_RECURSE "${OUT}")
execute_process(
  COMMAND "${CLI}" run --corpus "${SOURCE}/data/scenarios" --tables "${SOURCE}/data/tables"
          --repetitions 0 --jobs 2 --out "${OUT}"
  RESULT_VARIABLE run_status)
if(NOT run_status EQUAL 0)
  message(FATAL_ERROR "smoothbench run exited with ${run_status}")
endif()
execute_process(
  COMMAND "${CLI}" compare --all-columns --report "${SOURCE}/reports/reference" "${OUT}"
  RESULT_VARIABLE compare_status)
if(NOT compare_status EQUAL 0)
  message(FATAL_ERROR "the default corpus no longer matches reports/reference (compare exited "
                      "with ${compare_status}; see the list above); if the change is intended, "
                      "regenerate the reference")
endif()
