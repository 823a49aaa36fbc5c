// The docs' exit codes are the tool's: reads the exit-code table of bench/README.md ("## Exit
// codes": | code | commands | when |) and checks every (code, command) it lists against the
// built `smoothbench`: each is provoked and the exit code compared, or, where a code cannot be
// provoked from outside (an internal error), found in the command's --help or in bench/cli/.
// Both ways: a code the table lists without a probe here fails, and so does a probe whose code
// the table does not list, every `Exit codes:` line of a --help must agree with the table, and
// every kExit constant of bench/cli/commands.hpp must be in it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "support/temp_dir.hpp"

namespace smoothbench {
namespace {

const std::filesystem::path kSourceDir = SMOOTHBENCH_SOURCE_DIR;
const std::filesystem::path kScenarios = kSourceDir / "data" / "scenarios";
const char* const kEvery = "every command";
const std::vector<std::string> kCommands = {"list",    "solve",    "measure", "run",
                                            "merge",   "compare",  "generate", "report"};

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string scenario(const std::string& name) { return quoted((kScenarios / name).string()); }

struct Run {
  int exit_code = -1;
  std::string out;
};

// `smoothbench <arguments>` (shell-quoted where needed): its exit code and its stdout + stderr.
Run smoothbench(const std::string& arguments) {
  const std::string command = quoted(SMOOTHBENCH_CLI) + " " + arguments + " 2>&1";
  Run result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.out.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// A documented row: the code and the commands it names (or kEvery).
struct DocRow {
  int code = 0;
  std::vector<std::string> commands;
};

std::vector<DocRow> documentedRows() {
  const std::string text = readText(kSourceDir / "bench" / "README.md");
  const auto begin = text.find("\n## Exit codes\n");
  if (begin == std::string::npos) return {};
  const auto end = text.find("\n## ", begin + 1);
  std::istringstream section(text.substr(begin, end - begin));
  const std::regex row(R"(^\|\s*(\d+)\s*\|([^|]*)\|.*\|\s*$)");
  const std::regex command(R"(`([a-z]+)`)");
  std::vector<DocRow> rows;
  for (std::string line; std::getline(section, line);) {
    std::smatch match;
    if (!std::regex_match(line, match, row)) continue;
    DocRow doc;
    doc.code = std::stoi(match[1]);
    const std::string commands = match[2];
    if (commands.find(kEvery) != std::string::npos) {
      doc.commands.push_back(kEvery);
    } else {
      for (std::sregex_iterator it(commands.begin(), commands.end(), command), last; it != last;
           ++it) {
        doc.commands.push_back((*it)[1]);
      }
    }
    rows.push_back(std::move(doc));
  }
  return rows;
}

using Key = std::pair<int, std::string>;  // (code, command or kEvery)

std::set<Key> documentedKeys() {
  std::set<Key> keys;
  for (const DocRow& row : documentedRows()) {
    for (const std::string& command : row.commands) keys.insert({row.code, command});
  }
  return keys;
}

// The codes a command's --help lists on its "Exit codes:" line (empty: it has none).
std::set<int> helpCodes(const std::string& command) {
  const std::string help = smoothbench(command + " --help").out;
  const auto at = help.find("Exit codes:");
  if (at == std::string::npos) return {};
  const std::string line = help.substr(at, help.find('\n', at) - at);
  const std::regex code(R"((?:: |; )(\d+) )");
  std::set<int> codes;
  for (std::sregex_iterator it(line.begin(), line.end(), code), last; it != last; ++it) {
    codes.insert(std::stoi((*it)[1]));
  }
  return codes;
}

// Starts `smoothbench <arguments>` without waiting (output to `log`).
pid_t startCli(const std::vector<std::string>& arguments, const std::filesystem::path& log) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  std::vector<std::string> copies = arguments;
  std::string program = SMOOTHBENCH_CLI;
  std::vector<char*> argv = {program.data()};
  for (auto& argument : copies) argv.push_back(argument.data());
  argv.push_back(nullptr);
  std::FILE* out = std::freopen(log.c_str(), "w", stdout);
  if (out == nullptr || ::dup2(STDOUT_FILENO, STDERR_FILENO) < 0) ::_exit(127);
  ::execv(program.c_str(), argv.data());
  ::_exit(127);
}

// A run that waits on an external solver that never answers, stopped by `signal_number` once
// its journal exists: the exit code.
int stoppedRunExitCode(const testing::ScopedTempDir& dir, int signal_number) {
  const auto manifest = dir.write(
      "silent.json",
      R"({"name": "silent", "description": "reads requests, never answers",
          "command": ["sh", "-c", "cat > /dev/null"]})");
  const auto out = dir / ("out-" + std::to_string(signal_number));
  const pid_t pid = startCli({"run", "--corpus", (kScenarios / "ex-basic-2d-deg6.json").string(),
                              "--solvers", "silent", "--external", manifest.string(),
                              "--no-tables", "--repetitions", "0", "--progress", "never", "--out",
                              out.string()},
                             dir / ("log-" + std::to_string(signal_number)));
  const auto journal = out / "run-journal.jsonl";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!std::filesystem::exists(journal) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the solve has started
  ::kill(pid, signal_number);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// How each documented (code, command) is checked: a function that fails the test (with
// EXPECT_*) when the tool disagrees.
using Probe = std::function<void(const testing::ScopedTempDir&)>;

void expectExit(const std::string& arguments, int code) {
  const Run run = smoothbench(arguments);
  EXPECT_EQ(run.exit_code, code) << "smoothbench " << arguments << "\n" << run.out;
}

// A small run of one scenario, composite only, quality only: its output directory.
std::filesystem::path smallRun(const testing::ScopedTempDir& dir, const std::string& name,
                               const std::string& solvers) {
  const auto out = dir / name;
  const Run run = smoothbench("run --corpus " + scenario("ex-basic-2d-deg6.json") +
                              " --solvers " + solvers +
                              " --no-tables --no-report --repetitions 0 --progress never --out " +
                              quoted(out.string()));
  EXPECT_EQ(run.exit_code, 0) << run.out;
  return out;
}

std::map<Key, Probe> probes() {
  const std::string basic = scenario("ex-basic-2d-deg6.json");
  std::map<Key, Probe> p;
  p[{0, kEvery}] = [=](const auto& dir) {
    expectExit("--version", 0);
    expectExit("list", 0);
    expectExit("solve --scenario " + basic + " --solver composite", 0);
    expectExit("generate --family random-2d --count 1 --seed 1 --out " +
                   quoted((dir / "gen").string()),
               0);
    const auto old_run = smallRun(dir, "old", "composite");
    expectExit("compare " + quoted(old_run.string()) + " " + quoted(old_run.string()), 0);
  };
  p[{1, kEvery}] = [=](const auto& dir) {
    expectExit("solvee", 1);                                        // unknown command
    expectExit("solve --scenario " + basic + " --bogus", 1);        // unknown option
    expectExit("solve --scenario " + basic + " --solver nope", 1);  // unknown solver
    expectExit("solve --scenario " + basic + " --solver composite --set w1=-1", 1);
    expectExit("solve --scenario " + quoted((dir / "missing.json").string()) +
                   " --solver composite",
               1);
    expectExit("compare " + quoted((dir / "none").string()) + " " +
                   quoted((dir / "none").string()),
               1);
    expectExit("report --in " + quoted((dir / "none").string()), 1);
    expectExit("merge --out " + quoted((dir / "m").string()) + " " +
                   quoted((dir / "none").string()),
               1);
  };
  p[{1, "list"}] = [=](const auto& dir) {
    expectExit("list --corpus " + quoted((dir / "no-such-dir").string()), 1);
  };
  p[{1, "run"}] = [=](const auto& dir) {
    dir.write("corpus/bad.json", "{\"name\": \"bad\"");
    std::filesystem::copy_file(kScenarios / "ex-basic-2d-deg6.json",
                               dir / "corpus" / "ex-basic-2d-deg6.json");
    const auto out = dir / "skipped";
    expectExit("run --corpus " + quoted((dir / "corpus").string()) +
                   " --solvers composite --no-tables --no-report --repetitions 0 --progress "
                   "never --out " +
                   quoted(out.string()),
               1);
    EXPECT_TRUE(std::filesystem::exists(out / "results.json"));  // written, then exit 1
    expectExit("run --resume --corpus " + basic +
                   " --solvers composite --no-tables --repetitions 0 --out " +
                   quoted((dir / "never-ran").string()),
               1);
  };
  p[{1, "measure"}] = [=](const auto& dir) {
    const auto path = dir.write(
        "path3d.json", R"({"segments": [{"type": "line", "start": [0, 0, 0], "end": [1, 0, 0]}]})");
    expectExit("measure --scenario " + basic + " --path " + quoted(path.string()), 1);
  };
  p[{1, "generate"}] = [=](const auto& dir) {
    expectExit("generate --family nope --count 1 --seed 1 --out " + quoted((dir / "g").string()),
               1);
  };
  p[{2, "solve"}] = [=](const auto&) {
    // bounded-curvature takes no waypoints: status unsupported.
    expectExit("solve --scenario " + scenario("paper-fig9.json") + " --solver bounded-curvature",
               2);
  };
  p[{2, "measure"}] = [=](const auto& dir) {
    const auto path =
        dir.write("short.json", R"({"segments": [{"type": "line", "start": [0, 0], "end": [1, 0]}]})");
    expectExit("measure --scenario " + basic + " --path " + quoted(path.string()), 2);
  };
  p[{3, "solve"}] = [=](const auto&) {
    EXPECT_TRUE(helpCodes("solve").count(3)) << "solve --help names no exit code 3";
  };
  // An output directory that cannot be made, even by root: nothing can be created in /proc. (An
  // --out under a file is bad input instead, exit 1.)
  const std::string unwritable = "/proc/smoothbench-docs-probe";
  p[{3, "run"}] = [=](const auto&) {
    expectExit("run --corpus " + basic + " --solvers composite --no-tables --repetitions 0 --out " +
                   unwritable,
               3);
  };
  p[{3, "merge"}] = [=](const auto& dir) {
    const auto shard = smallRun(dir, "shard", "composite");
    expectExit("merge --out " + unwritable + " " + quoted(shard.string()), 3);
  };
  p[{3, "report"}] = [=](const auto& dir) {
    const auto in = smallRun(dir, "in", "composite");
    expectExit("report --in " + quoted(in.string()) + " --out " + unwritable, 3);
  };
  p[{3, kEvery}] = [=](const auto&) {
    // An escaped exception: main() turns it into kExitInternalError = 3.
    const std::string main_cpp = readText(kSourceDir / "bench" / "cli" / "main.cpp");
    const std::regex caught(
        R"(catch \(const std::exception& e\) \{[^}]*return kExitInternalError;)");
    EXPECT_TRUE(std::regex_search(main_cpp, caught)) << "bench/cli/main.cpp";
  };
  p[{4, "compare"}] = [=](const auto& dir) {
    const auto both = smallRun(dir, "both", "composite,dubins");
    const auto one = smallRun(dir, "one", "composite");
    // The dubins rows are missing from NEW: a regression.
    expectExit("compare " + quoted(both.string()) + " " + quoted(one.string()), 4);
  };
  p[{130, "run"}] = [=](const auto& dir) { EXPECT_EQ(stoppedRunExitCode(dir, SIGINT), 130); };
  p[{143, "run"}] = [=](const auto& dir) { EXPECT_EQ(stoppedRunExitCode(dir, SIGTERM), 143); };
  return p;
}

std::string keyName(const Key& key) { return std::to_string(key.first) + " / " + key.second; }

TEST(DocsExitCodes, TheTableIsFoundAndNamesKnownCommands) {
  const auto rows = documentedRows();
  ASSERT_GE(rows.size(), 5u) << "no exit-code table under '## Exit codes' in bench/README.md";
  for (const DocRow& row : rows) {
    EXPECT_FALSE(row.commands.empty()) << "row of code " << row.code << " names no command";
    for (const std::string& command : row.commands) {
      EXPECT_TRUE(command == kEvery ||
                  std::find(kCommands.begin(), kCommands.end(), command) != kCommands.end())
          << "unknown command '" << command << "' for code " << row.code;
    }
  }
}

TEST(DocsExitCodes, EveryDocumentedCodeHasAProbeAndEveryProbeIsDocumented) {
  const auto documented = documentedKeys();
  const auto checks = probes();
  for (const Key& key : documented) {
    EXPECT_TRUE(checks.count(key)) << "bench/README.md documents exit code " << keyName(key)
                                   << ": add a probe for it to this test";
  }
  for (const auto& [key, probe] : checks) {
    EXPECT_TRUE(documented.count(key)) << "the tool gives exit code " << keyName(key)
                                       << ", which bench/README.md does not document";
  }
}

TEST(DocsExitCodes, EachDocumentedCodeIsTheToolsBehaviour) {
  const auto checks = probes();
  for (const Key& key : documentedKeys()) {
    const auto probe = checks.find(key);
    if (probe == checks.end()) continue;  // reported by the test above
    SCOPED_TRACE("exit code " + keyName(key));
    const testing::ScopedTempDir dir("probe-" + std::to_string(key.first));
    probe->second(dir);
  }
}

TEST(DocsExitCodes, TheHelpTextsAgreeWithTheTable) {
  const auto documented = documentedKeys();
  for (const std::string& command : kCommands) {
    const std::set<int> help = helpCodes(command);
    if (help.empty()) continue;  // this command's --help lists no codes
    std::set<int> allowed, own;
    for (const auto& [code, who] : documented) {
      if (who == kEvery || who == command) allowed.insert(code);
      if (who == command) own.insert(code);
    }
    for (int code : help) {
      EXPECT_TRUE(allowed.count(code))
          << command << " --help lists exit code " << code << ", bench/README.md does not";
    }
    for (int code : own) {
      EXPECT_TRUE(help.count(code)) << "bench/README.md documents exit code " << code << " of "
                                    << command << ", its --help does not";
    }
  }
  // compare's summary line names its regression code too.
  EXPECT_NE(smoothbench("--help").out.find("exit 4 on a regression"), std::string::npos);
}

TEST(DocsExitCodes, TheExitConstantsAreAllDocumented) {
  const std::string header = readText(kSourceDir / "bench" / "cli" / "commands.hpp");
  const std::regex constant(R"(inline constexpr int (kExit\w+) = (\d+);)");
  std::set<int> documented;
  for (const auto& [code, who] : documentedKeys()) documented.insert(code);
  int found = 0;
  for (std::sregex_iterator it(header.begin(), header.end(), constant), last; it != last; ++it) {
    ++found;
    EXPECT_TRUE(documented.count(std::stoi((*it)[2])))
        << (*it)[1] << " = " << (*it)[2] << " is not in bench/README.md's exit-code table";
  }
  EXPECT_GE(found, 5) << "no kExit constants found in bench/cli/commands.hpp";
}

}  // namespace
}  // namespace smoothbench
