// The "Performance profiles" section, profiles.csv and one figure per metric
// (figures/profile-<metric>.svg). Definitions: bench/verdicts/performance_profile.hpp. The
// profiles are drawn and written for the main configurations (bench/verdicts/compared_rows.hpp);
// the best value of an instance is taken over every configuration. Time profiles rest on
// timing: their CSV rows say depends_on_timing = yes and their table sits under a heading that
// `compare --report` leaves out.
#include <fmt/format.h>

#include <cmath>

#include "bench/io/csv.hpp"
#include "bench/report/report_sections.hpp"
#include "bench/report/report_text.hpp"
#include "bench/report/svg_figure.hpp"
#include "bench/results/result_schema.hpp"
#include "bench/verdicts/performance_profile.hpp"
#include "bench/verdicts/ranking.hpp"

namespace smoothbench {
namespace {

bool isTimingMetric(std::string_view metric) {
  const ResultColumn* column = findResultColumn(metric);
  return column && column->source == ColumnSource::kTiming;
}

// The fraction of c's instances with r ≤ τ (NaN ratios are not c's instances).
double fractionWithin(const std::vector<std::vector<double>>& ratios, std::size_t c, double tau) {
  std::size_t within = 0, count = 0;
  for (const auto& row : ratios) {
    if (std::isnan(row[c])) continue;
    ++count;
    if (std::isfinite(row[c]) && row[c] <= tau) ++within;  // ρ(∞): the finite ratios
  }
  return count == 0 ? 0.0 : static_cast<double>(within) / static_cast<double>(count);
}

std::string profileFigure(const PerformanceProfile& profile, const ComparedRows& compared,
                          const FigureStyles& styles) {
  const double x_max = std::max(std::log10(profile.tau.back()), 1e-3);
  SvgFigure figure(fmt::format("Performance profile: {}", columnTitle(profile.metric)),
                   "log10 τ (ratio to the best configuration of the instance)",
                   "fraction of instances with r ≤ τ");
  figure.setBounds(0.0, x_max * 1.02, 0.0, 1.02, false);
  // Each configuration in its style of the run (bench/report/svg_figure.hpp).
  std::vector<LabelledPath> series;
  for (const ProfileCurve& curve : profile.curves) {
    const Configuration& configuration = compared.configurations[curve.configuration];
    // No path, only the style key (set one by one: a braced temporary trips GCC 12's
    // -Wmaybe-uninitialized on the empty path).
    LabelledPath entry;
    entry.solver = configuration.solver;
    entry.params = configuration.params;
    series.push_back(std::move(entry));
  }
  const StyledSeries styled = styleSeries(series, &styles, false);
  for (std::size_t k = 0; k < profile.curves.size(); ++k) {
    const ProfileCurve& curve = profile.curves[k];
    std::vector<PlotPoint> steps;
    for (std::size_t t = 0; t < profile.tau.size(); ++t) {
      const double x = std::log10(profile.tau[t]);
      if (t > 0) steps.push_back({x, curve.fraction[t - 1]});
      steps.push_back({x, curve.fraction[t]});
    }
    steps.push_back({x_max * 1.02, curve.fraction.back()});
    figure.addStyledPolyline(steps, styled.styles[k], 2.0);
    figure.addLegendLine(configurationLabel(compared.configurations[curve.configuration]),
                         styled.styles[k]);
  }
  return figure.render();
}

}  // namespace

void renderProfilesSection(const ReportContext& context, SectionOutput& out) {
  const ComparedRows& compared = context.compared;
  if (compared.configurations.size() < 2 || compared.instances.empty()) return;
  const std::vector<std::size_t> main = mainConfigurations(compared);
  const bool with_figures = context.options.figures != ReportOptions::Figures::kNone;
  std::string csv =
      csvLine({"metric", "solver", "params", "tau", "fraction", "scenarios", "depends_on_timing"});
  std::string& md = out.markdown;
  md += fmt::format(
      "Dolan–Moré performance profiles over the {} problem instances: on each instance, r = the "
      "configuration's value / the best feasible value of any configuration (1 when tied within "
      "1e-6); r = ∞ where the configuration is not feasible, or its path does not define the "
      "metric (a kinked polyline's κmax). ρ(τ) = the fraction of the instances it ran (not "
      "`unsupported`; for time, timed) with r ≤ τ: ρ(1) is how often it is the best, ρ(∞) how "
      "often it gives a usable answer. Drawn for the main configurations; "
      "[profiles.csv](profiles.csv) has their curves on each metric's τ grid.\n\n",
      compared.instances.size());
  for (const auto metric : kVerdictMetrics) {
    const PerformanceProfile profile = performanceProfile(compared, metric, main);
    const auto ratios = performanceRatios(compared, metric);
    const std::string flag = isTimingMetric(metric) ? "yes" : "no";
    for (const auto& curve : profile.curves) {
      const Configuration& configuration = compared.configurations[curve.configuration];
      for (std::size_t t = 0; t < profile.tau.size(); ++t) {
        csv += csvLine({std::string(metric), configuration.solver, configuration.params,
                        formatNumber(profile.tau[t]), formatNumber(curve.fraction[t]),
                        std::to_string(curve.scenarios), flag});
      }
    }
    if (profile.curves.empty()) continue;
    md +=
        fmt::format("### {}{}\n\n", columnTitle(metric), isTimingMetric(metric) ? " (timing)" : "");
    md +=
        "| configuration | instances | ρ(1) | ρ(1.01) | ρ(1.1) | ρ(2) | ρ(10) | ρ(∞) |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& curve : profile.curves) {
      md += fmt::format(
          "| {} | {} |",
          markdownCell(configurationLabel(compared.configurations[curve.configuration])),
          curve.scenarios);
      for (const double tau : {1.0, 1.01, 1.1, 2.0, 10.0, HUGE_VAL}) {
        md += fmt::format(" {} |",
                          formatReportNumber(fractionWithin(ratios, curve.configuration, tau)));
      }
      md += "\n";
    }
    md += "\n";
    if (with_figures) {
      const std::string name = "figures/profile-" + std::string(metric) + ".svg";
      out.files.push_back({name, profileFigure(profile, compared, context.styles)});
      md += fmt::format("![performance profile, {}]({})\n\n", columnTitle(metric), name);
    }
  }
  out.files.push_back({"profiles.csv", csv});
}

}  // namespace smoothbench
