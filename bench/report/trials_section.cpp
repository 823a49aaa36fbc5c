// The "Trials: success rates and distributions" section, trials.csv and box-plot figures: for
// every group of problem instances — each corpus family (claims' scenarioFamily: "corpus" for
// hand-made scenarios, the family name for generated ones) and each scenario planned in several
// trials — and every configuration that ran on at least a quarter of the group's instances:
// instances run (not unsupported), feasible ones, the success rate (feasible fraction) with its
// 95 % Wilson interval, and Tukey box statistics (bench/verdicts/distribution.hpp) of length,
// κmax and time over the feasible instances that define them. The figures
// (figures/boxes-<group>-<metric>.svg) print the failure count (instances run − feasible) over
// each box; an axis spanning more than 100× is drawn in log10.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "bench/claims/claim_evaluation.hpp"
#include "bench/io/csv.hpp"
#include "bench/report/report_sections.hpp"
#include "bench/report/report_text.hpp"
#include "bench/report/svg_figure.hpp"
#include "bench/results/feasibility.hpp"
#include "bench/results/result_schema.hpp"
#include "bench/verdicts/distribution.hpp"

namespace smoothbench {
namespace {

constexpr std::string_view kBoxMetrics[] = {"length", "max_curvature", "time_median_us"};

struct Group {
  std::string name;  // "family corpus", "scenario paper-fig13"
  std::string stem;  // file stem
  std::vector<std::size_t> instances;
};

struct ConfigurationSummary {
  std::size_t configuration = 0;
  std::size_t ran = 0, feasible = 0;
  SuccessRate rate;
  std::map<std::string_view, std::optional<BoxStatistics>> boxes;
};

std::vector<Group> groupsOf(const ComparedRows& compared) {
  std::map<std::string, Group> families, scenarios;
  for (std::size_t i = 0; i < compared.instances.size(); ++i) {
    const ProblemInstance& instance = compared.instances[i];
    const std::string family = scenarioFamily(instance.scenario);
    Group& f = families[family];
    f.name = "family " + family;
    f.stem = "family-" + fileStem(family);
    f.instances.push_back(i);
    if (instance.trial) {
      Group& s = scenarios[instance.scenario];
      s.name = "scenario " + instance.scenario;
      s.stem = "scenario-" + fileStem(instance.scenario);
      s.instances.push_back(i);
    }
  }
  std::vector<Group> out;
  for (auto& [name, group] : families) out.push_back(std::move(group));
  for (auto& [name, group] : scenarios) {
    if (group.instances.size() > 1) out.push_back(std::move(group));
  }
  return out;
}

std::vector<ConfigurationSummary> summarize(const ComparedRows& compared, const Group& group) {
  std::vector<ConfigurationSummary> out;
  for (std::size_t c = 0; c < compared.configurations.size(); ++c) {
    ConfigurationSummary summary;
    summary.configuration = c;
    std::map<std::string_view, std::vector<double>> values;
    for (const std::size_t i : group.instances) {
      const ResultRow* row = compared.rows[i][c];
      if (!row || row->status == "unsupported") continue;
      ++summary.ran;
      if (!isFeasible(*row)) continue;
      ++summary.feasible;
      for (const auto metric : kBoxMetrics) {
        if (const auto value = comparableValue(*row, metric)) values[metric].push_back(*value);
      }
    }
    if (summary.ran == 0 || 4 * summary.ran < group.instances.size()) continue;
    summary.rate = successRate(static_cast<long>(summary.feasible), static_cast<long>(summary.ran));
    for (const auto metric : kBoxMetrics) summary.boxes[metric] = boxStatistics(values[metric]);
    out.push_back(std::move(summary));
  }
  return out;
}

std::string boxCell(const std::optional<BoxStatistics>& box) {
  if (!box) return "—";
  return fmt::format("{} [{}, {}]", formatReportNumber(box->median), formatReportNumber(box->q1),
                     formatReportNumber(box->q3));
}

std::string boxFigure(const Group& group, std::string_view metric,
                      const std::vector<ConfigurationSummary>& summaries,
                      const ComparedRows& compared, const FigureStyles& styles) {
  double low = HUGE_VAL, high = -HUGE_VAL;
  for (const auto& s : summaries) {
    const auto& box = s.boxes.at(metric);
    if (!box) continue;
    low = std::min({low, box->whisker_low, box->outliers.empty() ? low : box->outliers.front()});
    high = std::max({high, box->whisker_high, box->outliers.empty() ? high : box->outliers.back()});
  }
  const bool log_axis = low > 0 && high / low > 100;
  const auto y = [&](double v) { return log_axis ? std::log10(v) : v; };
  if (!(low <= high)) low = 0, high = 1;
  double y_low = y(low), y_high = y(high);
  const double pad = 0.08 * std::max(y_high - y_low, 1e-9 * std::max(1.0, std::abs(y_high)));
  y_low -= pad;
  y_high += 2 * pad;
  const std::string y_label = (log_axis ? "log10 " : "") + columnTitle(metric);
  SvgFigure figure(fmt::format("{}: {} of feasible instances (failures above each box)", group.name,
                               columnTitle(metric)),
                   "configuration", y_label);
  const double count = static_cast<double>(summaries.size());
  figure.setBounds(0.3, count + 0.7, y_low, y_high, false);
  // Each configuration in its colour of the run (bench/report/svg_figure.hpp).
  std::vector<LabelledPath> series;
  for (const auto& s : summaries) {
    const Configuration& configuration = compared.configurations[s.configuration];
    // No path, only the style key (set one by one: a braced temporary trips GCC 12's
    // -Wmaybe-uninitialized on the empty path).
    LabelledPath entry;
    entry.solver = configuration.solver;
    entry.params = configuration.params;
    series.push_back(std::move(entry));
  }
  const StyledSeries styled = styleSeries(series, &styles, false);
  for (std::size_t k = 0; k < summaries.size(); ++k) {
    const auto& s = summaries[k];
    const double x = static_cast<double>(k + 1);
    const std::string& color = styled.styles[k].color;
    const std::size_t failures = s.ran - s.feasible;
    const auto& box = s.boxes.at(metric);
    if (box) {
      const double w = 0.3;
      figure.addStyledPolyline({{x - w, y(box->q1)},
                                {x + w, y(box->q1)},
                                {x + w, y(box->q3)},
                                {x - w, y(box->q3)},
                                {x - w, y(box->q1)}},
                               styled.styles[k], 1.5);
      figure.addSegments({{{x - w, y(box->median)}, {x + w, y(box->median)}},
                          {{x, y(box->q3)}, {x, y(box->whisker_high)}},
                          {{x, y(box->q1)}, {x, y(box->whisker_low)}},
                          {{x - w / 2, y(box->whisker_high)}, {x + w / 2, y(box->whisker_high)}},
                          {{x - w / 2, y(box->whisker_low)}, {x + w / 2, y(box->whisker_low)}}},
                         color, 1.5, 1.0);
      for (const double v : box->outliers) figure.addMarker({x, y(v)}, color, "circle");
    }
    figure.addText({x, y_high - 0.5 * pad}, fmt::format("{} failed", failures));
    figure.addLegendLine(
        fmt::format("{}. {}", k + 1, configurationLabel(compared.configurations[s.configuration])),
        styled.styles[k]);
  }
  return figure.render();
}

}  // namespace

void renderTrialsSection(const ReportContext& context, SectionOutput& out) {
  const ComparedRows& compared = context.compared;
  if (compared.instances.empty()) return;
  const bool with_figures = context.options.figures != ReportOptions::Figures::kNone;
  std::string csv = csvLine({"group", "solver", "params", "instances", "feasible", "success_rate",
                             "success_low", "success_high", "metric", "count", "q1", "median", "q3",
                             "whisker_low", "whisker_high", "outliers", "depends_on_timing"});
  std::string& md = out.markdown;
  md +=
      "Success rate = feasible instances / instances run (not `unsupported`), with its 95 % "
      "Wilson interval; distributions (median [Q1, Q3]) over the feasible instances that define "
      "the metric. Groups: each corpus family, and each scenario planned in several trials "
      "(`plan.trials`: every trial plans with seed + trial, and every solver smooths every "
      "trial's path). Shown: configurations that ran on at least a quarter of a group's "
      "instances; [trials.csv](trials.csv) has the box statistics.\n\n";
  for (const Group& group : groupsOf(compared)) {
    const auto summaries = summarize(compared, group);
    if (summaries.empty()) continue;
    md +=
        fmt::format("### {} ({} instances)\n\n", markdownCell(group.name), group.instances.size());
    md += fmt::format(
        "| configuration | instances | feasible | success rate [95 % CI] | {} | {} | {} |\n",
        columnTitle("length") + " median [Q1, Q3]",
        columnTitle("max_curvature") + " median [Q1, Q3]",
        columnTitle("time_median_us") + " median [Q1, Q3]");
    md += "|---|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& s : summaries) {
      const Configuration& configuration = compared.configurations[s.configuration];
      md += fmt::format(
          "| {} | {} | {} | {} [{}, {}] | {} | {} | {} |\n",
          markdownCell(configurationLabel(configuration)), s.ran, s.feasible,
          formatReportNumber(static_cast<double>(s.feasible) / static_cast<double>(s.ran)),
          formatReportNumber(s.rate.interval ? std::optional(s.rate.interval->low) : std::nullopt),
          formatReportNumber(s.rate.interval ? std::optional(s.rate.interval->high) : std::nullopt),
          boxCell(s.boxes.at("length")), boxCell(s.boxes.at("max_curvature")),
          boxCell(s.boxes.at("time_median_us")));
      for (const auto metric : kBoxMetrics) {
        const auto& box = s.boxes.at(metric);
        std::vector<std::string> outliers;
        if (box) {
          for (const double v : box->outliers) outliers.push_back(formatNumber(v));
        }
        const bool timing = metric == "time_median_us";
        csv += csvLine({group.name, configuration.solver, configuration.params,
                        std::to_string(s.ran), std::to_string(s.feasible),
                        formatNumber(static_cast<double>(s.feasible) / static_cast<double>(s.ran)),
                        s.rate.interval ? formatNumber(s.rate.interval->low) : "",
                        s.rate.interval ? formatNumber(s.rate.interval->high) : "",
                        std::string(metric), box ? std::to_string(box->count) : "0",
                        box ? formatNumber(box->q1) : "", box ? formatNumber(box->median) : "",
                        box ? formatNumber(box->q3) : "", box ? formatNumber(box->whisker_low) : "",
                        box ? formatNumber(box->whisker_high) : "",
                        fmt::format("{}", fmt::join(outliers, " ")), timing ? "yes" : "no"});
      }
    }
    md += "\n";
    if (!with_figures) continue;
    for (const auto metric : kBoxMetrics) {
      const std::string name =
          fmt::format("figures/boxes-{}-{}.svg", group.stem, std::string(metric));
      out.files.push_back({name, boxFigure(group, metric, summaries, compared, context.styles)});
      md += fmt::format("![{}, {}]({})\n\n", markdownCell(group.name), columnTitle(metric), name);
    }
  }
  out.files.push_back({"trials.csv", csv});
}

}  // namespace smoothbench
