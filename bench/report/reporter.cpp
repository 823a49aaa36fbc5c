#include "bench/report/reporter.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "bench/io/atomic_write.hpp"
#include "bench/io/csv.hpp"
#include "bench/io/median.hpp"
#include "bench/report/claims_section.hpp"
#include "bench/report/distance_table.hpp"
#include "bench/report/report_text.hpp"
#include "bench/report/scenario_section.hpp"
#include "bench/report/section6_report.hpp"
#include "bench/report/svg_figure.hpp"
#include "bench/results/result_schema.hpp"

namespace smoothbench {
namespace {

constexpr double kTieTolerance = 1e-6;

std::string csvNumber(const std::optional<double>& value) {
  return value ? formatNumber(*value) : std::string();
}

std::string columnTitle(const std::string& column) {
  if (column == "max_curvature") return "κmax (1/m)";
  if (column == "length") return "length (m)";
  if (column == "time_median_us") return "time (µs, median)";
  if (column == "bending_energy") return "∫κ²ds (1/m)";
  if (column == "curvature_jumps") return "curvature jumps";
  return column;
}

// The paper's key for a column: its time is quoted in seconds under "time_s".
std::string paperKey(const std::string& column) {
  return column == "time_median_us" ? "time_s" : column;
}

std::string paperTitle(const std::string& column) {
  return column == "time_median_us" ? "paper time (s, Matlab)" : "paper";
}

std::optional<double> paperValue(const TableRowDefinition& row, const std::string& column) {
  const auto it = row.paper.find(paperKey(column));
  if (it == row.paper.end()) return std::nullopt;
  return it->second;
}

std::optional<double> ratio(const std::optional<double>& numerator,
                            const std::optional<double>& denominator) {
  if (!numerator || !denominator || !(*denominator > 0)) return std::nullopt;
  return *numerator / *denominator;
}

std::string formatRatio(const std::optional<double>& value) {
  return value ? formatReportNumber(value) + "×" : "—";
}

bool isOk(const ResultRow* row) {
  return row && row->status == "ok";
}

std::string statusText(const ResultRow* row) {
  if (!row) return "missing";
  return row->status;
}

// The result rows of a table for one scenario, in row order (nullptr where there is none).
std::vector<const ResultRow*> tableResults(const TableDefinition& table,
                                           const std::string& scenario,
                                           const std::vector<ResultRow>& rows) {
  std::vector<const ResultRow*> out;
  for (const auto& row : table.rows) out.push_back(findRowResult(table, row, scenario, rows));
  return out;
}

std::vector<LabelledPath> okPaths(const TableDefinition& table,
                                  const std::vector<const ResultRow*>& results) {
  std::vector<LabelledPath> paths;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    if (!isOk(results[i]) || results[i]->path.empty()) continue;
    paths.push_back({table.rows[i].label, results[i]->path});
  }
  return paths;
}

struct Output {
  std::vector<OutputFile> files;
  void add(const std::filesystem::path& relative, std::string content) {
    files.push_back({relative, std::move(content)});
  }
};

void writeRunSection(const RunHeader& h, std::string& md) {
  md += "<a id=\"run\"></a>\n\n## Run\n\n| field | value |\n|---|---|\n";
  const std::pair<const char*, const std::string*> fields[] = {
      {"tool version", &h.tool_version},
      {"git revision", &h.git_revision},
      {"build type", &h.build_type},
      {"compiler", &h.compiler},
      {"CPU", &h.cpu},
      {"date (UTC)", &h.date_utc},
      {"corpus version", &h.corpus_version},
      {"timing method", &h.timing_method},
      {"shard", &h.shard},
      {"command line", &h.command_line}};
  for (const auto& [name, value] : fields) {
    md += fmt::format("| {} | {} |\n", name, value->empty() ? "—" : markdownCell(*value));
  }
  md += "\n";
  if (h.skipped_files.empty()) {
    md += "Skipped corpus files: none.\n\n";
  } else {
    md += fmt::format("Skipped corpus files ({}; not in the results):\n\n", h.skipped_files.size());
    for (const auto& file : h.skipped_files) md += "- " + markdownCell(file) + "\n";
    md += "\n";
  }
}

// The solvers of the run as recorded (what each minimizes, from its capabilities); for a results
// file written before they were recorded, the solvers met in the rows.
std::vector<RunHeader::SolverEntry> runSolvers(const ResultSet& results) {
  std::vector<RunHeader::SolverEntry> solvers = results.header.solvers;
  for (const auto& row : results.rows) {
    const bool known = std::any_of(solvers.begin(), solvers.end(),
                                   [&](const auto& entry) { return entry.name == row.solver; });
    if (!known) solvers.push_back({row.solver, ""});
  }
  return solvers;
}

void writeSolvers(const std::vector<RunHeader::SolverEntry>& solvers, std::string& md) {
  md += "<a id=\"solvers\"></a>\n\n## Solvers and what each minimizes\n\n";
  if (solvers.empty()) md += "No solver was run.\n";
  for (const auto& solver : solvers) {
    md += fmt::format("- **{}**: {}\n", solver.name,
                      solver.minimizes.empty() ? "(not recorded in this results file)"
                                               : markdownCell(solver.minimizes));
  }
  md += "\n";
}

// Median times of the table's rows of the reference solver against each other solver's rows of
// the table on one scenario, both ok, same run.
std::string speedupLine(const TableDefinition& table, const std::vector<const ResultRow*>& found,
                        const std::string& reference) {
  std::string out;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const ResultRow* ours = found[i];
    if (table.rows[i].solver != reference || !isOk(ours) || !ours->time_median_us) continue;
    for (std::size_t j = 0; j < table.rows.size(); ++j) {
      const ResultRow* other = found[j];
      if (table.rows[j].solver == reference || !isOk(other)) continue;
      const auto r = ratio(other->time_median_us, ours->time_median_us);
      if (!r) continue;
      // `compare` leaves out lines of this form (" faster than " or " slower than ", ending
      // "same run.").
      const bool faster = *r >= 1.0;
      out += fmt::format(
          "- {} ({}) is {} {} than {} ({}), median times {} µs vs {} µs, same run.\n", reference,
          ours->params.empty() ? "defaults" : markdownCell(ours->params),
          formatRatio(faster ? *r : 1.0 / *r), faster ? "faster" : "slower", other->solver,
          other->params.empty() ? "defaults" : markdownCell(other->params),
          formatReportNumber(ours->time_median_us), formatReportNumber(other->time_median_us));
    }
  }
  return out;
}

void writeTable(const TableDefinition& table, const std::vector<std::string>& scenarios,
                const ResultSet& results, const std::string& reference, bool with_figures,
                Output& output, std::string& md) {
  md += "### " + table.title + "\n\n";
  if (!table.paper_reference.empty()) md += "Source: " + table.paper_reference + ".\n\n";

  std::vector<std::string> csv_header = {"table",  "scenario", "row",    "solver",
                                         "params", "status",   "message"};
  for (const auto& column : table.columns) {
    csv_header.push_back(column);
    csv_header.push_back("paper_" + paperKey(column));
  }
  std::string csv = csvLine(csv_header);

  for (const auto& scenario : scenarios) {
    const auto found = tableResults(table, scenario, results.rows);
    md += "Scenario `" + scenario + "`:\n\n| Method | solver | params |";
    std::string rule = "|---|---|---|";
    for (const auto& column : table.columns) {
      md += fmt::format(" {} | {} |", columnTitle(column), paperTitle(column));
      rule += "---:|---:|";
    }
    md += " status |\n" + rule + "---|\n";
    for (std::size_t i = 0; i < table.rows.size(); ++i) {
      const auto& row = table.rows[i];
      const ResultRow* result = found[i];
      md += fmt::format("| {} | {} | {} |", markdownCell(row.label), row.solver,
                        result ? markdownCell(result->params) : "—");
      std::vector<std::string> fields = {table.id,
                                         scenario,
                                         row.label,
                                         row.solver,
                                         result ? result->params : "",
                                         statusText(result),
                                         result ? result->message : ""};
      for (const auto& column : table.columns) {
        std::optional<double> ours;
        if (isOk(result)) ours = resultNumber(*result, column);
        const auto paper = paperValue(row, column);
        md += fmt::format(" {} | {} |", formatReportNumber(ours), formatReportNumber(paper));
        fields.push_back(csvNumber(ours));
        fields.push_back(csvNumber(paper));
      }
      std::string status = statusText(result);
      if (result && !result->message.empty() && !isOk(result)) status += ": " + result->message;
      md += fmt::format(" {} |\n", markdownCell(status));
      csv += csvLine(fields);
    }
    md += "\n";
    const std::string speedup = speedupLine(table, found, reference);
    if (!speedup.empty()) md += speedup + "\n";

    const auto paths = okPaths(table, found);
    if (with_figures && !paths.empty()) {
      const std::string stem = fileStem(table.id + "-" + scenario);
      output.add("figures/" + stem + "-paths.svg",
                 pathsFigure(table.id + ", " + scenario +
                                 ": paths, control polygons (dashed), "
                                 "curvature combs",
                             paths));
      output.add(
          "figures/" + stem + "-curvature.svg",
          curvatureProfileFigure(table.id + ", " + scenario + ": curvature profiles κ(s)", paths));
      md += fmt::format("![{0} paths](figures/{0}-paths.svg)\n\n", stem);
      md += fmt::format("![{0} curvature](figures/{0}-curvature.svg)\n\n", stem);
    }
  }
  if (!table.notes.empty()) md += "Notes: " + table.notes + "\n\n";
  md += fmt::format("CSV: [{0}.csv]({0}.csv)\n\n", table.id);
  output.add(table.id + ".csv", csv);
}

std::optional<double> settingNumber(const ResultRow* row, const std::string& name) {
  if (!row) return std::nullopt;
  auto settings = parseParams(row->params);
  if (!settings) return std::nullopt;
  const auto it = settings->find(name);
  if (it == settings->end()) return std::nullopt;
  if (const auto* number = std::get_if<double>(&it->second)) return *number;
  return std::nullopt;
}

// The sweep's solver is the one of its first row (the table definition's data, not a name here);
// its rows are joined by the trade-off line; rows with a "series" are drawn as that series' line
// (in the order of their κmax), every other row is a single point.
void writeSweep(const TableDefinition& table, const std::vector<std::string>& scenarios,
                const ResultSet& results, bool with_figures, Output& output, std::string& md) {
  const std::string swept = table.rows.empty() ? std::string() : table.rows.front().solver;
  md += "### " + table.title + "\n\n";
  if (!table.paper_reference.empty()) md += "Source: " + table.paper_reference + ".\n\n";
  std::vector<std::string> csv_header = {"table",  "scenario", "row", "solver", "params",
                                         "status", "message",  "w1",  "w2"};
  for (const auto& column : table.columns) csv_header.push_back(column);
  std::string csv = csvLine(csv_header);

  for (const auto& scenario : scenarios) {
    const auto found = tableResults(table, scenario, results.rows);
    md += "Scenario `" + scenario + "`:\n\n| Method | solver | w1 | w2 |";
    std::string rule = "|---|---|---:|---:|";
    for (const auto& column : table.columns) {
      md += fmt::format(" {} |", columnTitle(column));
      rule += "---:|";
    }
    md += " status |\n" + rule + "---|\n";
    std::vector<TradeoffPoint> sweep, others;
    std::vector<TradeoffSeries> series;
    for (std::size_t i = 0; i < table.rows.size(); ++i) {
      const auto& row = table.rows[i];
      const ResultRow* result = found[i];
      const bool composite = row.solver == swept && row.series.empty();
      const auto w1 = settingNumber(result, "w1");
      const auto w2 = settingNumber(result, "w2");
      md += fmt::format("| {} | {} | {} | {} |", markdownCell(row.label), row.solver,
                        formatReportNumber(w1), formatReportNumber(w2));
      std::vector<std::string> fields = {table.id,
                                         scenario,
                                         row.label,
                                         row.solver,
                                         result ? result->params : "",
                                         statusText(result),
                                         result ? result->message : "",
                                         csvNumber(w1),
                                         csvNumber(w2)};
      for (const auto& column : table.columns) {
        std::optional<double> ours;
        if (isOk(result)) ours = resultNumber(*result, column);
        md += fmt::format(" {} |", formatReportNumber(ours));
        fields.push_back(csvNumber(ours));
      }
      md += fmt::format(" {} |\n", markdownCell(statusText(result)));
      csv += csvLine(fields);
      const auto length = isOk(result) ? resultNumber(*result, "length") : std::nullopt;
      const auto max_curvature =
          isOk(result) ? resultNumber(*result, "max_curvature") : std::nullopt;
      if (!length || !max_curvature) continue;
      const TradeoffPoint point{row.label, *max_curvature, *length};
      if (!row.series.empty()) {
        auto line = std::find_if(series.begin(), series.end(),
                                 [&](const TradeoffSeries& s) { return s.label == row.series; });
        if (line == series.end()) {
          series.push_back(TradeoffSeries{row.series, {}});
          line = series.end() - 1;
        }
        line->points.push_back(point);
      } else {
        (composite ? sweep : others).push_back(point);
      }
    }
    md += "\n";
    if (with_figures && (!sweep.empty() || !others.empty() || !series.empty())) {
      const std::string stem = fileStem(table.id + "-" + scenario);
      output.add("figures/" + stem + "-tradeoff.svg",
                 tradeoffFigure(scenario + ": length vs max curvature across weights", sweep,
                                others, series));
      md += fmt::format("![{0} trade-off](figures/{0}-tradeoff.svg)\n\n", stem);
    }
  }
  if (!table.notes.empty()) md += "Notes: " + table.notes + "\n\n";
  md += fmt::format("CSV: [{0}.csv]({0}.csv)\n\n", table.id);
  output.add(table.id + ".csv", csv);
}

enum class Outcome { kWin, kLoss, kTie, kBothFailed };

Outcome compare(const ResultRow& reference, const ResultRow& baseline, std::string_view metric) {
  const auto a = reference.status == "ok" ? resultNumber(reference, metric) : std::nullopt;
  const auto b = baseline.status == "ok" ? resultNumber(baseline, metric) : std::nullopt;
  if (!a && !b) return Outcome::kBothFailed;
  if (!a) return Outcome::kLoss;
  if (!b) return Outcome::kWin;
  const double tolerance = kTieTolerance * std::max({1.0, std::abs(*a), std::abs(*b)});
  if (*a < *b - tolerance) return Outcome::kWin;
  if (*a > *b + tolerance) return Outcome::kLoss;
  return Outcome::kTie;
}

const char* outcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::kWin:
      return "win";
    case Outcome::kLoss:
      return "loss";
    case Outcome::kTie:
      return "tie";
    case Outcome::kBothFailed:
      return "both_failed";
  }
  return "";
}

struct PairTally {
  int pairs = 0;
  int reference_failed = 0;
  int baseline_failed = 0;
  std::map<Outcome, int> length, curvature;
  std::vector<double> time_ratios;
  void add(const ResultRow& reference, const ResultRow& baseline, Outcome l, Outcome k) {
    ++pairs;
    if (reference.status != "ok") ++reference_failed;
    if (baseline.status != "ok") ++baseline_failed;
    ++length[l];
    ++curvature[k];
    if (reference.status == "ok" && baseline.status == "ok") {
      if (auto r = ratio(baseline.time_median_us, reference.time_median_us)) {
        time_ratios.push_back(*r);
      }
    }
  }
};

std::string tallyText(const std::map<Outcome, int>& counts) {
  auto get = [&](Outcome o) {
    const auto it = counts.find(o);
    return it == counts.end() ? 0 : it->second;
  };
  return fmt::format("{} / {} / {}", get(Outcome::kWin), get(Outcome::kLoss), get(Outcome::kTie));
}

void writePaired(const ResultSet& results, const std::string& reference, Output& output,
                 std::string& md) {
  md += "<a id=\"paired\"></a>\n\n## Paired comparison over the corpus\n\n";
  md += fmt::format(
      "Reference: **{0}** (the run's first solver). On each scenario every {0} result is paired "
      "with every result of each other solver (the baseline). W / L / T = {0} shorter (or lower "
      "κmax) / longer (higher) / equal within a relative 1e-6. Failures are counted, not "
      "dropped: only {0} failed = loss, only the baseline failed = win. Time ratio = baseline "
      "median time / {0} median time (both ok, same run).\n\n",
      reference);
  // Unique result rows by (scenario, solver, params), first occurrence kept, input order.
  std::vector<const ResultRow*> unique;
  std::set<std::tuple<std::string, std::string, std::string>> seen;
  for (const auto& row : results.rows) {
    if (seen.insert({row.scenario, row.solver, row.params}).second) unique.push_back(&row);
  }
  std::vector<std::string> scenarios, baselines;
  for (const auto* row : unique) {
    if (std::find(scenarios.begin(), scenarios.end(), row->scenario) == scenarios.end()) {
      scenarios.push_back(row->scenario);
    }
    if (row->solver != reference &&
        std::find(baselines.begin(), baselines.end(), row->solver) == baselines.end()) {
      baselines.push_back(row->solver);
    }
  }
  std::sort(scenarios.begin(), scenarios.end());

  std::string csv = csvLine(
      {"scenario", "reference", "baseline", "baseline_params", "reference_params",
       "reference_status", "baseline_status", "reference_length", "baseline_length",
       "length_outcome", "reference_max_curvature", "baseline_max_curvature", "curvature_outcome",
       "reference_time_median_us", "baseline_time_median_us", "time_ratio"});
  std::map<std::string, PairTally> overall;
  std::vector<std::tuple<std::string, std::string, PairTally>> per_scenario;
  for (const auto& scenario : scenarios) {
    for (const auto& baseline : baselines) {
      PairTally tally;
      for (const auto* ours : unique) {
        if (ours->scenario != scenario || ours->solver != reference) continue;
        for (const auto* other : unique) {
          if (other->scenario != scenario || other->solver != baseline) continue;
          const Outcome l = compare(*ours, *other, "length");
          const Outcome k = compare(*ours, *other, "max_curvature");
          tally.add(*ours, *other, l, k);
          overall[baseline].add(*ours, *other, l, k);
          const bool both_ok = ours->status == "ok" && other->status == "ok";
          csv += csvLine(
              {scenario, reference, baseline, other->params, ours->params, ours->status,
               other->status, csvNumber(resultNumber(*ours, "length")),
               csvNumber(resultNumber(*other, "length")), outcomeName(l),
               csvNumber(resultNumber(*ours, "max_curvature")),
               csvNumber(resultNumber(*other, "max_curvature")), outcomeName(k),
               csvNumber(ours->time_median_us), csvNumber(other->time_median_us),
               both_ok ? csvNumber(ratio(other->time_median_us, ours->time_median_us)) : ""});
        }
      }
      if (tally.pairs) per_scenario.emplace_back(scenario, baseline, std::move(tally));
    }
  }
  output.add("paired.csv", csv);

  const std::string head =
      "| pairs | length W / L / T | κmax W / L / T | reference failed | baseline failed | "
      "median time ratio |\n";
  md += "Summary by baseline:\n\n| baseline " + head + "|---|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& baseline : baselines) {
    const auto it = overall.find(baseline);
    if (it == overall.end()) continue;
    const PairTally& t = it->second;
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", baseline, t.pairs,
                      tallyText(t.length), tallyText(t.curvature), t.reference_failed,
                      t.baseline_failed, formatRatio(median(t.time_ratios)));
  }
  md += "\n";
  constexpr std::size_t kMaxLines = 200;
  md += "Per scenario";
  if (per_scenario.size() > kMaxLines) {
    md += fmt::format(" (first {} of {} lines; all pairs in paired.csv)", kMaxLines,
                      per_scenario.size());
  }
  md += ":\n\n| scenario | baseline " + head + "|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t i = 0; i < per_scenario.size() && i < kMaxLines; ++i) {
    const auto& [scenario, baseline, t] = per_scenario[i];
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", scenario, baseline, t.pairs,
                      tallyText(t.length), tallyText(t.curvature), t.reference_failed,
                      t.baseline_failed, formatRatio(median(t.time_ratios)));
  }
  md += "\nCSV: [paired.csv](paired.csv)\n\n";
}

void writeFailures(const ResultSet& results, Output& output, std::string& md) {
  md += "<a id=\"failures\"></a>\n\n## Failure rows\n\n";
  std::string csv = csvLine({"scenario", "solver", "params", "setting", "status", "message"});
  std::string table;
  int count = 0;
  for (const auto& row : results.rows) {
    if (row.status == "ok") continue;
    ++count;
    table += fmt::format("| {} | {} | {} | {} | {} |\n", markdownCell(row.scenario),
                         markdownCell(row.solver), markdownCell(row.params),
                         markdownCell(row.status), markdownCell(row.message));
    csv += csvLine({row.scenario, row.solver, row.params, row.setting, row.status, row.message});
  }
  if (count == 0) {
    md += "None: every solve returned status ok.\n\n";
  } else {
    md += fmt::format("{} of {} result rows are failures.\n\n", count, results.rows.size());
    md +=
        "| scenario | solver | params | status | message |\n|---|---|---|---|---|\n" + table + "\n";
  }
  md += "CSV: [failures.csv](failures.csv)\n";
  output.add("failures.csv", csv);
}

// The tables (kind "table", "sweep" or "distance") whose scenarios are in the results, each with
// the ones that are; the others are named in `left_out` with the reason.
struct PresentTable {
  const TableDefinition* table;
  std::vector<std::string> scenarios;
};

std::vector<PresentTable> presentTables(const std::vector<TableDefinition>& tables,
                                        const std::string& kind,
                                        const std::vector<ScenarioRows>& corpus,
                                        std::vector<std::string>& left_out) {
  std::vector<PresentTable> present;
  for (const auto& table : tables) {
    if (table.kind != kind) continue;
    PresentTable entry{&table, {}};
    std::vector<std::string> missing;
    for (const auto& scenario : table.scenarios) {
      const bool found = std::any_of(corpus.begin(), corpus.end(),
                                     [&](const auto& s) { return s.name == scenario; });
      (found ? entry.scenarios : missing).push_back(scenario);
    }
    if (entry.scenarios.empty()) {
      left_out.push_back(fmt::format("{} (its scenario{} {} not in the results)", table.id,
                                     missing.size() == 1 ? "" : "s", fmt::join(missing, ", ")));
      continue;
    }
    if (!missing.empty()) {
      left_out.push_back(
          fmt::format("{} on {} (not in the results)", table.id, fmt::join(missing, ", ")));
    }
    present.push_back(std::move(entry));
  }
  return present;
}

bool scenarioFiguresFor(const ReportOptions& options, std::size_t index) {
  switch (options.figures) {
    case ReportOptions::Figures::kAll:
      return true;
    case ReportOptions::Figures::kFirst:
      return index < options.scenario_figures;
    case ReportOptions::Figures::kTables:
    case ReportOptions::Figures::kNone:
      return false;
  }
  return false;
}

std::string figuresLine(const ReportOptions& options, std::size_t scenarios) {
  switch (options.figures) {
    case ReportOptions::Figures::kAll:
      return "Figures: every scenario's.";
    case ReportOptions::Figures::kFirst:
      if (options.scenario_figures >= scenarios) return "Figures: every scenario's.";
      return fmt::format(
          "Figures: the first {} of {} scenarios' (name order; `--figures all` draws every one).",
          options.scenario_figures, scenarios);
    case ReportOptions::Figures::kTables:
      return "Figures: only the paper tables' and sweeps' (`--figures tables`).";
    case ReportOptions::Figures::kNone:
      return "Figures: none (`--figures none`).";
  }
  return "";
}

}  // namespace

std::vector<OutputFile> renderReport(const ResultSet& results,
                                     const std::vector<TableDefinition>& tables,
                                     const ReportOptions& options,
                                     const std::vector<ClaimDefinition>& claims) {
  Output output;
  const std::vector<ScenarioRows> corpus = scenariosOf(results.rows);
  const std::vector<RunHeader::SolverEntry> solvers = runSolvers(results);
  const std::string reference = solvers.empty() ? std::string() : solvers.front().name;
  std::vector<std::string> left_out;
  const auto paper_tables = presentTables(tables, "table", corpus, left_out);
  const auto sweeps = presentTables(tables, "sweep", corpus, left_out);
  const auto distances = presentTables(tables, "distance", corpus, left_out);
  const bool table_figures = options.figures != ReportOptions::Figures::kNone;
  // The paper's section 6 and the claims: rendered first, so the index knows whether they exist.
  std::vector<std::pair<std::filesystem::path, std::string>> section6_files;
  std::string section6;
  writeSection6Report(results.rows, section6_files, section6, table_figures);
  const ClaimsSection claims_section = claimsSection(claims, results.rows);

  std::string md = "# smoothbench report\n\n";
  md += fmt::format("{} result rows: {} solver{} on {} scenario{}.\n\n", results.rows.size(),
                    solvers.size(), solvers.size() == 1 ? "" : "s", corpus.size(),
                    corpus.size() == 1 ? "" : "s");
  // Index.
  md += "## Contents\n\n- [Run](#run)\n- [Solvers](#solvers)\n- [Scenarios](#scenarios)\n";
  for (const auto& scenario : corpus) {
    std::size_t ok = 0;
    for (const ResultRow* row : scenario.rows) ok += row->status == "ok" ? 1 : 0;
    md += fmt::format("  - [{}](#{}): {}D, degree {}, {} of {} rows ok\n",
                      markdownCell(scenario.name), scenarioAnchor(scenario.name), scenario.dim,
                      scenario.degree, ok, scenario.rows.size());
  }
  if (!paper_tables.empty()) md += "- [Tables of the paper](#paper-tables)\n";
  if (solvers.size() > 1) md += "- [Paired comparison](#paired)\n";
  if (!sweeps.empty()) md += "- [Weight sweep](#sweep)\n";
  if (!distances.empty()) md += "- [Distance to the frontier](#distance)\n";
  if (!section6.empty()) md += "- [Section 6: waypoints, obstacles, RRT*](#section6)\n";
  if (!claims_section.markdown.empty()) md += "- [The paper's claims](#claims)\n";
  md += "- [Failure rows](#failures)\n\n";
  if (!left_out.empty()) {
    md += fmt::format("Paper tables and sweeps left out: {}.\n\n", fmt::join(left_out, "; "));
  }

  writeRunSection(results.header, md);
  writeSolvers(solvers, md);

  md += "<a id=\"scenarios\"></a>\n\n## Scenarios\n\n";
  md += figuresLine(options, corpus.size()) + " Numbers: 4 significant digits (results.csv has " +
        "them all); position and heading errors are the larger of start and goal; \"—\" where a " +
        "row has no measured path.\n\n";
  for (std::size_t i = 0; i < corpus.size(); ++i) {
    writeScenarioSection(corpus[i], scenarioFiguresFor(options, i), output.files, md);
  }

  if (!paper_tables.empty()) {
    md += "<a id=\"paper-tables\"></a>\n\n## Tables 1–4 of the paper, mirrored\n\n";
    md +=
        "Our numbers come from this run; the paper's (Cao et al., \"Smooth UAV Path Planning "
        "Based on Composite-Energy-Minimizing Bézier Curves\", Mathematics 2025, 13, 2318) are "
        "quoted beside them. The paper gives no coordinates for its examples, so its scenarios "
        "are recreated (data/README.md, \"Paper corpus\"): expect the same ballpark, not the same "
        "digits. The paper's times are seconds in Matlab; ours are microseconds of compiled "
        "code.\n\n";
    for (const auto& [table, scenarios] : paper_tables) {
      writeTable(*table, scenarios, results, reference, table_figures, output, md);
    }
  }
  if (solvers.size() > 1) writePaired(results, reference, output, md);
  if (!sweeps.empty()) {
    md += "<a id=\"sweep\"></a>\n\n## Weight sweep\n\n";
    for (const auto& [table, scenarios] : sweeps) {
      writeSweep(*table, scenarios, results, table_figures, output, md);
    }
  }
  if (!distances.empty()) {
    md += "<a id=\"distance\"></a>\n\n## Distance to the frontier\n\n";
    md +=
        "Excess length = 100 (L / L_over − 1) % of a row's curve over another row's on the same "
        "scenario (both ok). Tables of kind \"distance\" (data/tables) say which rows are "
        "measured over which.\n\n";
    for (const auto& [table, scenarios] : distances) {
      writeDistanceTable(*table, scenarios, results.rows, output.files, md);
    }
  }
  if (!section6.empty()) md += "<a id=\"section6\"></a>\n\n" + section6;
  for (auto& [relative, content] : section6_files) output.add(relative, std::move(content));
  if (!claims_section.markdown.empty()) {
    md += "<a id=\"claims\"></a>\n\n" + claims_section.markdown;
  }
  for (const auto& [name, content] : claims_section.files) output.add(name, content);
  writeFailures(results, output, md);
  output.add("report.md", std::move(md));  // last: it links the others
  return std::move(output.files);
}

Status writeReport(const ResultSet& results, const std::vector<TableDefinition>& tables,
                   const std::filesystem::path& out_dir, const ReportOptions& options,
                   const std::vector<ClaimDefinition>& claims) {
  for (const auto& file : renderReport(results, tables, options, claims)) {
    if (auto status = writeFileAtomically(out_dir / file.relative, file.content); !status) {
      return status;
    }
  }
  return okStatus();
}

}  // namespace smoothbench
