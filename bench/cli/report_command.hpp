// `smoothbench report --in DIR [--out DIR] [--tables DIR]` (bench/cli/command_report.cpp): reads
// DIR/results.json and writes report.md, the table CSVs and figures (bench/report/reporter.hpp)
// into DIR, or into --out. Conventions (exit codes, one-line errors) are those of
// bench/cli/commands.hpp.
#pragma once

namespace CLI {
class App;
}

namespace smoothbench {

void addReportCommand(CLI::App& app, int& exit_code);

}  // namespace smoothbench
