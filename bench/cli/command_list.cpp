// `smoothbench list`: the registered solvers with their parameters, and the scenarios of a corpus.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "bench/cli/commands.hpp"
#include "bench/cli/run_output.hpp"
#include "bench/cli/solver_options.hpp"
#include "bench/io/json_output.hpp"
#include "bench/scenario/corpus.hpp"
#include "bench/scenario/scenario_loader.hpp"
#include "solvers/solver_registry.hpp"

namespace smoothbench {
namespace {

constexpr std::string_view kCommand = "list";

struct ListOptions {
  std::string corpus;  // empty: the default corpus
  std::string format = "text";
  std::vector<std::string> external;  // --external manifests
};

std::string typeName(ParamType type) {
  switch (type) {
    case ParamType::kReal:
      return "real";
    case ParamType::kInteger:
      return "integer";
    case ParamType::kChoice:
      return "choice";
  }
  return "real";
}

std::string defaultText(const ParamSpec& spec) {
  return spec.type == ParamType::kChoice ? spec.default_choice : formatNumber(spec.default_number);
}

std::string domainText(const ParamSpec& spec) {
  if (spec.type != ParamType::kChoice) return spec.range.text();  // e.g. (0, 1e+09]
  std::string out;
  for (const auto& c : spec.choices) out += (out.empty() ? "" : "|") + c;
  return "{" + out + "}";
}

struct ScenarioEntry {
  std::string file;                // relative to the corpus directory
  std::optional<Problem> problem;  // empty when the file is invalid
};

OutputJson solversToJson(const SolverRegistry& registry) {
  OutputJson solvers = OutputJson::array();
  for (const Solver* solver : registry.all()) {
    OutputJson entry;
    entry["name"] = std::string(solver->name());
    entry["description"] = std::string(solver->description());
    entry["parameters"] = OutputJson::array();
    for (const auto& spec : solver->parameters()) {
      OutputJson p;
      p["name"] = spec.name;
      p["type"] = typeName(spec.type);
      if (spec.type == ParamType::kChoice) {
        p["default"] = spec.default_choice;
        p["choices"] = spec.choices;
      } else {
        p["default"] = numberToJson(spec.default_number);
        p["min"] = numberToJson(spec.range.lower);
        p["max"] = numberToJson(spec.range.upper);
        p["min_bound"] = std::string(endName(spec.range.lower_end));  // "open" or "closed"
        p["max_bound"] = std::string(endName(spec.range.upper_end));
      }
      p["description"] = spec.description;
      entry["parameters"].push_back(std::move(p));
    }
    solvers.push_back(std::move(entry));
  }
  return solvers;
}

void printJson(const SolverRegistry& registry, const std::filesystem::path& corpus,
               const std::vector<ScenarioEntry>& scenarios) {
  OutputJson out;
  out["solvers"] = solversToJson(registry);
  out["corpus"] = corpus.string();
  out["scenarios"] = OutputJson::array();
  for (const auto& entry : scenarios) {
    OutputJson s;
    s["file"] = entry.file;
    if (entry.problem) {
      s["name"] = entry.problem->name;
      s["dim"] = entry.problem->dim;
      s["degree"] = entry.problem->degree;
      s["tags"] = entry.problem->tags;
      s["valid"] = true;
    } else {
      s["valid"] = false;
    }
    out["scenarios"].push_back(std::move(s));
  }
  std::printf("%s\n", out.dump(2).c_str());
}

void printText(const SolverRegistry& registry, const std::filesystem::path& corpus,
               const std::vector<ScenarioEntry>& scenarios) {
  std::string text = "Solvers (set parameters with solve --set name=value):\n";
  for (const Solver* solver : registry.all()) {
    text += fmt::format("  {}: {}\n", solver->name(), solver->description());
    if (solver->parameters().empty()) text += "      (no parameters)\n";
    for (const auto& spec : solver->parameters()) {
      text +=
          fmt::format("      {:<16} {:<8} default {:<10} {:<24} {}\n", spec.name,
                      typeName(spec.type), defaultText(spec), domainText(spec), spec.description);
    }
  }
  text += fmt::format("\nScenarios in {}:\n", corpus.string());
  if (scenarios.empty()) text += "  (none)\n";
  for (const auto& entry : scenarios) {
    if (entry.problem) {
      text += fmt::format("  {:<32} {}D  degree {:<3} tags: {}\n", entry.problem->name,
                          entry.problem->dim, entry.problem->degree,
                          fmt::join(entry.problem->tags, " "));
    } else {
      text += fmt::format("  {:<32} INVALID (see stderr)\n", entry.file);
    }
  }
  std::fputs(text.c_str(), stdout);
}

int runList(const ListOptions& options) {
  auto registry = makeSolverRegistry(options.external);
  if (!registry) {
    reportError(kCommand, registry.error());
    return kExitInputError;
  }
  const std::filesystem::path corpus =
      options.corpus.empty() ? defaultCorpusDirectory() : std::filesystem::path(options.corpus);
  std::error_code ec;
  if (!std::filesystem::is_directory(corpus, ec)) {
    reportError(kCommand, "--corpus '" + corpus.string() + "': not an existing directory");
    return kExitInputError;
  }
  std::vector<ScenarioEntry> scenarios;
  std::vector<std::string> errors;
  // The files `run --corpus` takes from this directory (recursively), in the same order.
  for (const auto& file : collectCorpusFiles({corpus}, errors)) {
    auto problem = loadScenarioFile(file.file);
    if (problem) {
      scenarios.push_back({file.relative_name, std::move(problem).value()});
    } else {
      scenarios.push_back({file.relative_name, std::nullopt});
      errors.push_back(problem.error());
    }
  }
  // Rows are keyed by scenario name: `run` refuses a corpus in which two files share one, and so
  // does the listing of it.
  std::vector<std::pair<std::string, std::string>> name_and_file;
  for (const auto& entry : scenarios) {
    if (entry.problem)
      name_and_file.emplace_back(entry.problem->name, (corpus / entry.file).string());
  }
  if (const auto duplicates = duplicateNameMessages(name_and_file); !duplicates.empty()) {
    for (const auto& error : errors) reportError(kCommand, error);
    for (const auto& duplicate : duplicates) reportError(kCommand, duplicate);
    reportError(kCommand,
                "not listed: rename the scenarios above, or move a file out of " + corpus.string());
    return kExitInputError;
  }
  if (options.format == "json") {
    printJson(**registry, corpus, scenarios);
  } else {
    printText(**registry, corpus, scenarios);
  }
  std::fflush(stdout);
  for (const auto& error : errors) reportError(kCommand, error);
  return errors.empty() ? kExitOk : kExitInputError;
}

}  // namespace

void addListCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ListOptions>();
  CLI::App* command = app.add_subcommand(
      "list",
      "List the solvers with their parameters, and the scenarios of a corpus directory (its "
      "*.json files, recursively, as `run --corpus` takes them).");
  command->footer(
      "Exit codes: 0 ok; 1 the corpus directory is missing or a scenario file in it is invalid "
      "(the listing is still printed; one line per invalid file on stderr), or two files of it "
      "hold the same scenario name (both named on stderr; nothing is listed).");
  command->add_option("--corpus", options->corpus,
                      "Scenario directory (default: the source tree's data/scenarios, else "
                      "./data/scenarios)");
  command->add_option("--format", options->format, "Output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  addExternalOption(command, options->external);
  command->callback([options, &exit_code] { exit_code = runList(*options); });
}

}  // namespace smoothbench
