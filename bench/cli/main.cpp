// smoothbench: the command line. Each subcommand is one file (bench/cli/command_<name>.cpp,
// declared in bench/cli/commands.hpp); adding one is one more add...Command line below.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <string>
#include <vector>

#include "bench/build_info.hpp"
#include "bench/cli/bench_commands.hpp"
#include "bench/cli/commands.hpp"
#include "bench/cli/report_command.hpp"

int main(int argc, char** argv) {
  using namespace smoothbench;
  CLI::App app{
      "smoothbench: benchmark smooth UAV path planners (composite-energy Bézier curves "
      "and baselines) on scenario files"};
  app.set_version_flag("--version", "smoothbench " + std::string(kToolVersion));
  app.require_subcommand(1);

  int exit_code = kExitOk;
  addSolveCommand(app, exit_code);
  addListCommand(app, exit_code);
  addMeasureCommand(app, exit_code);
  addRunCommand(app, exit_code);
  addMergeCommand(app, exit_code);
  addCompareCommand(app, exit_code);
  addGenerateCommand(app, exit_code);
  addExportCommand(app, exit_code);
  addReportCommand(app, exit_code);

  // CLI11 answers a mistyped command ("solvee") with "A subcommand is required": name it instead.
  if (argc > 1 && argv[1][0] != '-') {
    const std::string given = argv[1];
    std::vector<std::string> names;
    for (const CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) {
      names.push_back(command->get_name());
    }
    if (std::find(names.begin(), names.end(), given) == names.end()) {
      reportError("", unknownCommandMessage(given, names));
      return kExitInputError;
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version: print and exit 0
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    reportError("", parseErrorMessage(app, std::vector<std::string>(argv + 1, argv + argc), e));
    return kExitInputError;
  } catch (const std::exception& e) {
    reportError("", std::string("internal error: ") + e.what());
    return kExitInternalError;
  }
  return exit_code;
}
