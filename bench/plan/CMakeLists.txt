# The planning stage: a scenario's `plan` block turned into waypoints (OMPL's RRTstar), once per
# scenario before any solver runs.
smoothbench_library(smoothbench_plan bench/plan
  SOURCES plan_scenario.cpp rrtstar_planner.cpp
  PUBLIC_DEPS smoothbench_solvers
  PRIVATE_DEPS smoothbench_ompl)
