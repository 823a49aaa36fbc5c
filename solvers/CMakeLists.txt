# The ground floor: geometry, path, problem, solver interface and registry, composite method.
# Includes nothing from baselines/ or bench/.
file(GLOB SOLVERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(smoothbench_solvers STATIC ${SOLVERS_SOURCES})
target_include_directories(smoothbench_solvers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(smoothbench_solvers PUBLIC Eigen3::Eigen PRIVATE smoothbench_warnings)
