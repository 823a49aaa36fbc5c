#include "bench/report/claims_section.hpp"

#include "bench/report/report_sections.hpp"

#include <fmt/format.h>

#include "bench/claims/claim_summary.hpp"
#include "bench/io/csv.hpp"
#include "bench/report/report_text.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

std::string intervalText(const ClaimFamilySummary& summary) {
  if (!summary.interval) return "—";
  return fmt::format("[{}, {}]", formatReportNumber(summary.interval->low),
                     formatReportNumber(summary.interval->high));
}

std::string failuresText(const ClaimFamilySummary& summary) {
  if (summary.first_failures.empty()) return "—";
  std::vector<std::string> names;
  for (const auto& name : summary.first_failures) names.push_back("`" + name + "`");
  std::string text = fmt::format("{}", fmt::join(names, ", "));
  if (static_cast<std::size_t>(summary.fails) > summary.first_failures.size()) text += ", …";
  return text;
}

void summaryTable(const ClaimsEvaluation& evaluated, bool timing, std::string& md) {
  const std::string mark = timing ? " (time ratio)" : "";
  md += fmt::format(
      "| claim | family | n{0} | holds{0} | fraction{0} | 95 % Wilson{0} | not applicable{0} | "
      "first failures{0} |\n|---|---|---:|---:|---:|---|---:|---|\n",
      mark);
  for (const auto& summary : evaluated.summaries) {
    if (summary.claim->depends_on_timing != timing) continue;
    for (const auto& family : summary.families) {
      if (!summary.claim->needs.empty()) {
        md += fmt::format("| {} | {} | 0 | — | — | — | {} | not evaluated |\n", summary.claim->id,
                          family.family, family.not_applicable);
        continue;
      }
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", summary.claim->id,
                        family.family, family.n(), family.holds,
                        formatReportNumber(family.fraction()), intervalText(family),
                        family.not_applicable, failuresText(family));
    }
  }
  md += "\n";
}

}  // namespace

ClaimsSection claimsSection(const std::vector<ClaimDefinition>& claims,
                            const std::vector<ResultRow>& rows) {
  ClaimsSection section;
  if (claims.empty()) return section;  // no claims file: no section, no files
  std::string& md = section.markdown;
  const ClaimsEvaluation evaluated = evaluateClaims(claims, rows);
  md +=
      "Each claim of data/claims.json is checked on every scenario with the rows it needs. "
      "n = scenarios where it was decided (its rows present and feasible: ok, collision-free), the "
      "fraction of them where "
      "it holds with a 95 % Wilson score interval; not applicable = rows missing or not feasible. "
      "Families: generated scenarios by the family in their name, hand-written ones as "
      "\"corpus\". Every verdict with its numbers: "
      "[claim_evaluations.csv](claim_evaluations.csv); summary: [claims.csv](claims.csv).\n\n";
  for (const auto& claim : claims) {
    md += fmt::format("- **{}** (section {}): \"{}\"", claim.id, markdownCell(claim.section),
                      markdownCell(claim.paper_words));
    // fmt rather than operator+ on temporaries: GCC 12 warns falsely (-Wrestrict) on the latter.
    if (!claim.notes.empty()) md += fmt::format(" {}", markdownCell(claim.notes));
    if (!claim.needs.empty())
      md += fmt::format(" **Not evaluated: needs {}.**", markdownCell(claim.needs));
    md += "\n";
  }
  md += "\n";
  summaryTable(evaluated, false, md);
  bool any_timing = false;
  for (const auto& claim : claims) any_timing |= claim.depends_on_timing;
  if (any_timing) {
    md +=
        "Claims on solve times (median times of this run; not applicable in a run without "
        "timing):\n\n";
    summaryTable(evaluated, true, md);
  }

  // The named failures of the quality claims with what decided them (timing claims' failures
  // change from run to run: they are in claim_evaluations.csv only).
  std::string failures;
  for (const auto& summary : evaluated.summaries) {
    if (summary.claim->depends_on_timing) continue;
    for (const auto& family : summary.families) {
      for (const auto& scenario : family.first_failures) {
        for (const auto& evaluation : evaluated.evaluations) {
          if (evaluation.claim != summary.claim->id || evaluation.scenario != scenario) continue;
          failures += fmt::format("| {} | `{}` | {} |\n", summary.claim->id, scenario,
                                  markdownCell(evaluation.evaluation.detail));
        }
      }
    }
  }
  if (!failures.empty()) {
    md += "First failures with the rows and numbers that decided them:\n\n";
    md += "| claim | scenario | rows and numbers |\n|---|---|---|\n" + failures + "\n";
  }

  std::string summary_csv = csvLine({"claim", "section", "family", "depends_on_timing", "evaluated",
                                     "n", "holds", "fails", "not_applicable", "fraction",
                                     "wilson_low", "wilson_high", "first_failures"});
  for (const auto& summary : evaluated.summaries) {
    for (const auto& family : summary.families) {
      summary_csv += csvLine(
          {summary.claim->id, summary.claim->section, family.family,
           summary.claim->depends_on_timing ? "yes" : "no",
           summary.claim->needs.empty() ? "yes" : "no: needs " + summary.claim->needs,
           std::to_string(family.n()), std::to_string(family.holds), std::to_string(family.fails),
           std::to_string(family.not_applicable), csvNumber(family.fraction()),
           csvNumber(family.interval ? std::optional<double>(family.interval->low) : std::nullopt),
           csvNumber(family.interval ? std::optional<double>(family.interval->high) : std::nullopt),
           fmt::format("{}", fmt::join(family.first_failures, " "))});
    }
  }
  std::string evaluations_csv =
      csvLine({"claim", "scenario", "family", "depends_on_timing", "verdict", "detail"});
  for (const auto& evaluation : evaluated.evaluations) {
    const ClaimDefinition* claim = nullptr;
    for (const auto& c : claims) {
      if (c.id == evaluation.claim) claim = &c;
    }
    evaluations_csv += csvLine({evaluation.claim, evaluation.scenario, evaluation.family,
                                claim && claim->depends_on_timing ? "yes" : "no",
                                std::string(claimVerdictName(evaluation.evaluation.verdict)),
                                evaluation.evaluation.detail});
  }
  section.files.emplace_back("claims.csv", std::move(summary_csv));
  section.files.emplace_back("claim_evaluations.csv", std::move(evaluations_csv));
  return section;
}

void renderClaimsSection(const ReportContext& context, SectionOutput& out) {
  ClaimsSection section = claimsSection(context.claims, context.results.rows);
  out.markdown = std::move(section.markdown);
  for (auto& [name, content] : section.files) out.files.push_back({name, std::move(content)});
}

}  // namespace smoothbench
