# The harness, one static library per stage. Layering rule: a folder may include only the folders
# it links (directly or through them), and links point downward only; the build enforces it, since
# a library's headers are reachable only through the include root of what it links:
#
#   io                 text forms and files: JSON reading (path-tracking cursor) and writing
#                      conventions, the JSON form of paths and solver values, CSV, the median
#   measure            the harness's metrics of a path (PathMetrics)
#   scenario  -> io    scenario files, the corpus, generated families
#   plan               a scenario's `plan` block turned into waypoints (OMPL's RRTstar)
#   results   -> io, measure     rows, the results schema, results.csv/json, compare, merge
#   tables    -> results         table definitions (data/tables)
#   claims    -> results         the paper's claims as data (data/claims.json), evaluated per
#                                scenario and summarized per family with Wilson intervals
#   export    -> results         a result set as OMPL's benchmark log and database (Planner Arena)
#   run       -> tables, plan    work list, measuring a solve into a row, quality and timing passes
#   verdicts  -> tables, claims  comparisons across solvers: feasible rows, paired outcomes,
#                                ranks, performance profiles, paired tests, trial distributions
#   report    -> verdicts        report.md, table CSVs, figures, comparing two reports
#   external  -> scenario        solvers that are executables (manifest, JSON Lines protocol)
#   cli                -> run, report, scenario, external, export, and baselines/ (privately): the
#                         subcommands; the executable smoothbench is its main.cpp
#   python             -> cli: the Python module smoothbench (SMOOTHBENCH_PYTHON)
#   microbench         (executable) -> run, report, baselines/
#
# Every library stands on solvers/ only below it. No library here links baselines/: the
# executables do, and hand the runner a SolverRegistry. A new file goes in the lowest folder whose
# concept it belongs to, and is listed in that folder's CMakeLists.txt.
add_subdirectory(io)
add_subdirectory(measure)
add_subdirectory(scenario)
add_subdirectory(plan)
add_subdirectory(external)
add_subdirectory(results)
add_subdirectory(export)
add_subdirectory(tables)
add_subdirectory(claims)
add_subdirectory(run)
add_subdirectory(verdicts)
add_subdirectory(report)
add_subdirectory(cli)
if(SMOOTHBENCH_PYTHON)
  add_subdirectory(python)
endif()
if(SMOOTHBENCH_BUILD_MICROBENCHMARKS)
  add_subdirectory(microbench)
endif()
