# The compared methods, one file each, and solver_list.cpp which registers every solver.
file(GLOB BASELINES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(smoothbench_baselines STATIC ${BASELINES_SOURCES})
target_link_libraries(smoothbench_baselines
  PUBLIC smoothbench_solvers
  PRIVATE smoothbench_warnings ${SMOOTHBENCH_NLOPT_TARGET} PkgConfig::IPOPT smoothbench_ompl)
