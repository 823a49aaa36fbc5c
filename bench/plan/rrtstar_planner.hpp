// The RRT* front end: OMPL's RRTstar finds a collision-free polyline from a problem's start to its
// goal inside the plan's box, among its obstacles (circles in 2D, spheres in 3D, inflated by the
// plan's margin).
//
// Reproducible: the budget is a number of iterations (one per evaluation of the planner's
// termination condition, that is, one per sample), never a time; every random number comes from
// generators seeded locally from plan.seed (the state sampler, the planner's goal-bias draw), so
// the same problem gives the same polyline whatever ran before in the process, and on this
// platform in every process. Nearest neighbours come from OMPL's GNAT, which picks its pivots at
// random (from the process-wide sequence) but answers exactly, so the tree does not depend on
// them. A state is valid when it lies strictly outside every inflated obstacle; a motion
// when the whole segment does (exact segment–sphere distance, not sampled).
#pragma once

#include <vector>

#include "solvers/expected.hpp"
#include "solvers/problem.hpp"
#include "solvers/types.hpp"

namespace smoothbench {

struct PlannedPolyline {
  /// start, interior vertices, goal (the exact start and goal positions).
  std::vector<Point> vertices;
  int iterations = 0;   // iterations run (the budget)
  double length = 0.0;  // metres
};

/// Plans problem.plan (which must be set; validateProblem's rules must hold). Errors: no
/// collision-free path to the goal was found within the budget (the message gives the budget and
/// the closest approach), or OMPL failed.
Expected<PlannedPolyline> planRrtStar(const Problem& problem);

}  // namespace smoothbench
