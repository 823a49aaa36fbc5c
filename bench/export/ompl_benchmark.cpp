#include "bench/export/ompl_benchmark.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string_view>
#include <utility>

#include "bench/results/feasibility.hpp"
#include "bench/results/result_schema.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

// One line of the log: no line break or other control character (each becomes a space).
std::string oneLine(std::string_view text) {
  std::string line(text);
  for (char& c : line) {
    if (std::iscntrl(static_cast<unsigned char>(c))) c = ' ';
  }
  return line;
}

// A value of an enum line, which '|' separates.
std::string enumValue(std::string_view text) {
  std::string value = oneLine(text);
  std::replace(value.begin(), value.end(), '|', '_');
  return value;
}

// One word: white space becomes '_'.
std::string oneWord(std::string_view text) {
  std::string word = oneLine(text);
  std::replace(word.begin(), word.end(), ' ', '_');
  return word.empty() ? std::string("unknown") : word;
}

std::optional<OmplValue> realValue(std::optional<double> value) {
  // OMPL's parser stores "nan" and "inf" as NULL but "-inf" as text: no non-finite value at all.
  if (!value || !std::isfinite(*value)) return std::nullopt;
  OmplValue out;
  out.kind = OmplValue::Kind::kReal;
  out.real = *value;
  out.text = formatNumber(*value);
  return out;
}

std::optional<OmplValue> integerValue(std::optional<long> value) {
  if (!value) return std::nullopt;
  OmplValue out;
  out.kind = OmplValue::Kind::kInteger;
  out.integer = *value;
  out.text = std::to_string(*value);
  return out;
}

// The index of `value` in `values`, appended when new.
long indexOf(std::vector<std::string>& values, const std::string& value) {
  const auto found = std::find(values.begin(), values.end(), value);
  if (found != values.end()) return static_cast<long>(found - values.begin());
  values.push_back(value);
  return static_cast<long>(values.size()) - 1;
}

// The results columns written as run properties after the fixed ones, with their OMPL type.
std::vector<OmplProperty> metricProperties() {
  std::vector<OmplProperty> properties;
  for (const auto& column : resultColumns()) {
    if (!isNumericResultColumn(column.name) || column.name == "feasible") continue;
    std::string type = column.type == ColumnType::kReal ? "REAL" : "INTEGER";
    if (column.name == "collision_free") type = "BOOLEAN";
    properties.push_back({std::string(column.name), type});
  }
  return properties;
}

std::string setupText(const RunHeader& header) {
  std::string setup;
  const auto line = [&setup](std::string_view key, std::string_view value) {
    if (!value.empty()) setup += fmt::format("{}: {}\n", key, oneLine(value));
  };
  line("smoothbench run of corpus", header.corpus_version);
  line("command line", header.command_line);
  line("tool version", header.tool_version);
  line("git revision", header.git_revision);
  line("build type", header.build_type);
  line("compiler", header.compiler);
  line("timing method", header.timing_method);
  line("shard", header.shard);
  line("reference solver", header.reference);
  for (const auto& solver : header.solvers) line("solver " + solver.name, solver.minimizes);
  for (const auto& skipped : header.skipped_files) line("skipped corpus file", skipped);
  if (setup.empty()) setup = "smoothbench run\n";
  return setup;
}

}  // namespace

bool isOmplWord(const std::string& text) {
  if (text.empty()) return false;
  return std::none_of(text.begin(), text.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return std::isspace(u) || std::iscntrl(u);
  });
}

std::string defaultOmplExperimentName(const ResultSet& results) {
  std::string version = results.header.corpus_version;
  const auto colon = version.find(':');
  if (colon != std::string::npos) version = version.substr(colon + 1);
  if (version.empty() || !isOmplWord(version)) return "smoothbench";
  return "smoothbench-corpus-" + version;
}

OmplExperiment omplExperimentFromResults(const ResultSet& results, const std::string& name) {
  const RunHeader& header = results.header;
  OmplExperiment experiment;
  experiment.name = name;
  experiment.version = oneWord(header.git_revision.empty() || header.git_revision == "unknown"
                                   ? header.tool_version
                                   : header.tool_version + "+" + header.git_revision);
  experiment.date = header.date_utc.empty() ? std::string("unknown") : oneLine(header.date_utc);
  experiment.setup = setupText(header);
  experiment.cpuinfo = (header.cpu.empty() ? std::string("unknown") : oneLine(header.cpu)) + "\n";

  std::vector<std::string> statuses;
  for (const auto& status : resultStatuses()) statuses.emplace_back(status.name);
  std::vector<std::string> scenarios;

  experiment.run_properties = {{"time", "REAL"},     {"solved", "BOOLEAN"}, {"status", "ENUM"},
                               {"scenario", "ENUM"}, {"trial", "INTEGER"},  {"dim", "INTEGER"},
                               {"degree", "INTEGER"}};
  const std::vector<OmplProperty> metrics = metricProperties();
  experiment.run_properties.insert(experiment.run_properties.end(), metrics.begin(), metrics.end());

  // Planners keyed by (solver, params), in order of first appearance.
  std::vector<std::pair<std::string, std::string>> keys;
  for (const auto& row : results.rows) {
    const std::pair<std::string, std::string> key{row.solver, row.params};
    auto found = std::find(keys.begin(), keys.end(), key);
    if (found == keys.end()) {
      keys.push_back(key);
      OmplPlanner planner;
      planner.name = oneLine(row.params.empty() ? row.solver : row.solver + "[" + row.params + "]");
      if (auto params = parseParams(row.params)) {
        for (const auto& [param, value] : *params) {
          const auto* number = std::get_if<double>(&value);
          planner.settings.push_back(oneLine(
              param + " = " + (number ? formatNumber(*number) : std::get<std::string>(value))));
        }
      } else {
        planner.settings.push_back("params = " + oneLine(row.params));
      }
      experiment.planners.push_back(std::move(planner));
      found = keys.end() - 1;
    }
    OmplPlanner& planner = experiment.planners[static_cast<std::size_t>(found - keys.begin())];

    std::vector<std::optional<OmplValue>> run;
    const std::optional<double> time =
        row.time_median_us ? std::optional<double>(*row.time_median_us / 1e6) : std::nullopt;
    run.push_back(realValue(time));
    run.push_back(integerValue(isFeasible(row) ? 1L : 0L));
    run.push_back(integerValue(indexOf(statuses, row.status)));
    run.push_back(integerValue(indexOf(scenarios, row.scenario)));
    run.push_back(integerValue(row.trial ? std::optional<long>(*row.trial) : std::nullopt));
    run.push_back(integerValue(static_cast<long>(row.dim)));
    run.push_back(integerValue(static_cast<long>(row.degree)));
    for (const auto& property : metrics) {
      std::optional<double> value;
      if (definesMetric(row, property.name)) value = resultNumber(row, property.name);
      if (property.type == "REAL") {
        run.push_back(realValue(value));
      } else if (value && std::isfinite(*value)) {
        run.push_back(integerValue(std::lround(*value)));
      } else {
        run.push_back(std::nullopt);
      }
    }
    if (time) experiment.total_time_s += *time;
    planner.runs.push_back(std::move(run));
  }

  OmplEnum status_enum{"status", {}};
  for (const auto& status : statuses) status_enum.values.push_back(enumValue(status));
  OmplEnum scenario_enum{"scenario", {}};
  for (const auto& scenario : scenarios) scenario_enum.values.push_back(enumValue(scenario));
  experiment.enums = {std::move(status_enum), std::move(scenario_enum)};

  if (!experiment.planners.empty()) {
    const std::size_t count = experiment.planners.front().runs.size();
    const bool same = std::all_of(experiment.planners.begin(), experiment.planners.end(),
                                  [count](const OmplPlanner& p) { return p.runs.size() == count; });
    if (same) experiment.runs_per_planner = static_cast<long>(count);
  }
  return experiment;
}

std::string formatOmplLog(const OmplExperiment& experiment) {
  std::string log;
  const auto add = [&log](const std::string& line) {
    log += line;
    log += '\n';
  };
  add(fmt::format("{} version {}", experiment.library, experiment.version));
  add("Experiment " + experiment.name);
  add("0 experiment properties");
  add("Running on " + experiment.hostname);
  add("Starting at " + experiment.date);
  add("<<<|");
  log += experiment.setup;
  add("|>>>");
  add("<<<|");
  log += experiment.cpuinfo;
  add("|>>>");
  add(fmt::format("{} is the random seed", experiment.seed));
  add(formatNumber(experiment.time_limit_s) + " seconds per run");
  add(formatNumber(experiment.memory_limit_mb) + " MB per run");
  if (experiment.runs_per_planner)
    add(fmt::format("{} runs per planner", *experiment.runs_per_planner));
  add(formatNumber(experiment.total_time_s) + " seconds spent to collect the data");
  add(fmt::format("{} enum types", experiment.enums.size()));
  for (const auto& type : experiment.enums) {
    std::string line = type.name;
    for (const auto& value : type.values) line += "|" + value;
    add(line);
  }
  add(fmt::format("{} planners", experiment.planners.size()));
  for (const auto& planner : experiment.planners) {
    add(planner.name);
    add(fmt::format("{} common properties", planner.settings.size()));
    for (const auto& setting : planner.settings) add(setting);
    add(fmt::format("{} properties for each run", experiment.run_properties.size()));
    for (const auto& property : experiment.run_properties) {
      add(property.name + " " + property.type);
    }
    add(fmt::format("{} runs", planner.runs.size()));
    for (const auto& run : planner.runs) {
      std::string line;
      for (const auto& value : run) {
        if (value) line += value->text;
        line += "; ";
      }
      add(line);
    }
    add(".");
  }
  return log;
}

}  // namespace smoothbench
