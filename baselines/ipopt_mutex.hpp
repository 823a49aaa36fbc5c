// One lock for every Ipopt solve in the process.
//
// Ipopt 3.11's MUMPS linear solver keeps global state: two Ipopt solves at once crash ("PB
// allocation in DMUMPS_LOAD_INIT", then a segmentation fault), whichever solvers run them.
// Solver::allowsConcurrentSolves() == false only keeps the runner from running one solver's
// solves at the same time; exact-length and bounded-curvature are two solvers, so each holds
// this lock around its Ipopt calls as well.
#pragma once

#include <mutex>

namespace smoothbench {

std::mutex& ipoptMutex();

}  // namespace smoothbench
