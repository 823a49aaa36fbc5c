// The `smoothbench` subcommands. Each lives in its own file bench/cli/command_<name>.cpp and is
// added to the application by one line in bench/cli/main.cpp:
//
//   void add<Name>Command(CLI::App& app, int& exit_code);
//
// The function registers a subcommand with its options; the subcommand's callback does the work
// and stores the process exit code in `exit_code` (the callback must not throw; main() still turns
// an escaped exception into an internal error). Conventions shared by every command:
//  - results go to stdout; an error is ONE line on stderr, printed with reportError();
//  - exit codes are the constants below.
#pragma once

#include <exception>
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}

namespace smoothbench {

inline constexpr int kExitOk = 0;
/// Bad command line, unreadable or invalid scenario, unknown solver, bad parameter value.
inline constexpr int kExitInputError = 1;
/// The solver ran but its status is not "ok" (solve prints its result before exiting).
inline constexpr int kExitSolveFailed = 2;
/// A bug: an exception escaped, or the harness could not measure a result.
inline constexpr int kExitInternalError = 3;
/// `compare`: the new results (or report) regress against the old ones.
inline constexpr int kExitRegression = 4;

/// Prints "smoothbench <command>: <message>" as one line on stderr (newlines become spaces).
void reportError(std::string_view command, std::string_view message);

/// While it lives, reportError also appends each line it prints to `lines`: a program that runs
/// a command in its own process (the Python module) gives the user the command's messages.
/// Not thread-safe: one capture at a time, on the thread that runs the command.
class ErrorCapture {
 public:
  explicit ErrorCapture(std::vector<std::string>& lines);
  ~ErrorCapture();
  ErrorCapture(const ErrorCapture&) = delete;
  ErrorCapture& operator=(const ErrorCapture&) = delete;

 private:
  std::vector<std::string>* previous_;
};

/// "unknown command 'solvee'; did you mean 'solve'? (commands: solve, list, ...)": the suggestion
/// is the command at the smallest edit distance, when that distance is at most 2.
std::string unknownCommandMessage(std::string_view given, const std::vector<std::string>& commands);

/// The one-line message for a command line CLI11 refused (`words`: the arguments without the
/// program name). A flag the command does not have: "unknown flag '--corpis' for run; did you
/// mean '--corpus'? (see smoothbench run --help)" (the flag at the smallest edit distance, when it
/// is at most 2, or the only flag that starts with the given text); any other error: CLI11's
/// message, pointing to the command's help.
std::string parseErrorMessage(CLI::App& app, const std::vector<std::string>& words,
                              const std::exception& error);

/// The check of every command's `--out` (a CLI11 validator): empty when `value` can be an output
/// directory (an existing directory, or a path that can be created as one); else why not, e.g.
/// "'results.csv' is not a directory (a file of that name exists); --out names the output
/// directory, created when missing".
std::string checkOutDirectory(const std::string& value);

void addSolveCommand(CLI::App& app, int& exit_code);
void addListCommand(CLI::App& app, int& exit_code);
void addMeasureCommand(CLI::App& app, int& exit_code);

}  // namespace smoothbench
