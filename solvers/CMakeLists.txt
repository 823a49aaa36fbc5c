# The ground floor: geometry, path, problem, solver interface and registry, composite method.
# Links and includes nothing from baselines/ or bench/.
smoothbench_library(smoothbench_solvers solvers
  SOURCES
    banded_cholesky.cpp
    bernstein_polynomial.cpp
    bezier_chain.cpp
    bezier.cpp
    chain_composite.cpp
    clearance.cpp
    composite_conditioning.cpp
    composite_energy.cpp
    composite_solver.cpp
    curve_geometry.cpp
    energy_matrices.cpp
    exact_functionals.cpp
    obstacle_splitting.cpp
    parameters.cpp
    path.cpp
    precise_derivatives.cpp
    problem.cpp
    quadrature.cpp
    solver.cpp
    solver_registry.cpp
  PUBLIC_DEPS Eigen3::Eigen Boost::headers)
# The metrics' quadrature evaluates 15 nodes at a time in loops with square roots, divisions and
# selects; GCC vectorizes them only without math-errno and trapping math. The values are the same
# (sqrt and / are correctly rounded either way); nothing here reads errno or the FP exception flags.
set_source_files_properties(exact_functionals.cpp PROPERTIES COMPILE_OPTIONS
                            "-fno-math-errno;-fno-trapping-math")
