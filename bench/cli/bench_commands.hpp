// The bench-run subcommands (each in its own file, added to the application in bench/cli/main.cpp):
//   run      bench/cli/command_run.cpp      run solvers over a corpus, write results (+ report)
//   merge    bench/cli/command_merge.cpp    join shard outputs into one result set
//   compare  bench/cli/command_compare.cpp  list changes between two result sets (regression mode)
//   generate bench/cli/command_generate.cpp write a seeded family of scenario files
//   export   bench/cli/command_export.cpp   a result set as OMPL's benchmark log or database
// Conventions (exit codes, one-line errors) are those of bench/cli/commands.hpp.
#pragma once

namespace CLI {
class App;
}

namespace smoothbench {

void addRunCommand(CLI::App& app, int& exit_code);
void addMergeCommand(CLI::App& app, int& exit_code);
void addCompareCommand(CLI::App& app, int& exit_code);
void addGenerateCommand(CLI::App& app, int& exit_code);
void addExportCommand(CLI::App& app, int& exit_code);

}  // namespace smoothbench
