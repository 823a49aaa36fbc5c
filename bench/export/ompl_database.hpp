// An OMPL benchmark experiment (bench/export/ompl_benchmark.hpp) as the SQLite database that
// OMPL's ompl_benchmark_statistics makes of its log, which Planner Arena opens: the same tables
// and columns (experiments, plannerConfigs, enums, runs, progress, and the views
// bestPlannerConfigsPerExperiment and bestPlannerConfigs that the script adds), the same rows,
// and the values stored as the script's inserts store them:
//  - experiments: one row (name, totaltime, timelimit, memorylimit, runcount (-1 without "runs
//    per planner"), version "<library> <version>", hostname, cpuinfo, date, seed as text, setup);
//  - plannerConfigs: one row per planner, settings = each common property line followed by
//    "\n;" (the script's concatenation);
//  - enums: (name, index, description) for every value of every enum type;
//  - runs: one row per run, with a column per run property (declared with its type: REAL,
//    INTEGER, BOOLEAN, ENUM), NULL for a missing value;
//  - progress: empty (no progress properties).
#pragma once

#include <filesystem>

#include "bench/export/ompl_benchmark.hpp"
#include "solvers/expected.hpp"

namespace smoothbench {

/// Writes the database to `file`, creating missing folders and replacing the file through a
/// temporary file in the same folder renamed over it (an existing database is left as it was
/// when writing fails). Errors name the file and SQLite's message.
Status writeOmplDatabase(const OmplExperiment& experiment, const std::filesystem::path& file);

}  // namespace smoothbench
