# The compared methods, one file each, and solver_list.cpp which registers every solver. Only
# builtin_solvers.hpp is public; the other headers are the baselines' own (tests reach them through
# smoothbench_baselines_internals).
add_library(smoothbench_baselines STATIC
  arc_length_hessian.cpp
  bending_objective.cpp
  bezier_variables.cpp
  bounded_curvature.cpp
  bounded_curvature_nlp.cpp
  cubic_spline.cpp
  curvature_bound_constraint.cpp
  dubins.cpp
  dubins_airplane.cpp
  dubins_geometry.cpp
  exact_bending.cpp
  exact_length.cpp
  graded_rule.cpp
  initial_guess.cpp
  ipopt_glue.cpp
  leg_chain.cpp
  movable_coordinates.cpp
  nlopt_glue.cpp
  ompl_smoothing.cpp
  ph_hermite.cpp
  ph_quintic.cpp
  smoothed_length_model.cpp
  smoothed_length_nlp.cpp
  solver_list.cpp
  time_limit.cpp)
smoothbench_expose(smoothbench_baselines PUBLIC baselines/builtin_solvers.hpp)
add_library(smoothbench_baselines_internals INTERFACE)
smoothbench_expose(smoothbench_baselines_internals INTERFACE baselines)
target_link_libraries(smoothbench_baselines
  PUBLIC smoothbench_solvers
  PRIVATE smoothbench_baselines_internals smoothbench_warnings ${SMOOTHBENCH_NLOPT_TARGET}
          PkgConfig::IPOPT smoothbench_ompl)
