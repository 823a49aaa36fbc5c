#include "bench/report/report_sections.hpp"

namespace smoothbench {

// Each defined in the file named beside it.
void renderRunSection(const ReportContext&, SectionOutput&);          // run_section.cpp
void renderSolversSection(const ReportContext&, SectionOutput&);      // run_section.cpp
void renderScenariosSection(const ReportContext&, SectionOutput&);    // scenario_section.cpp
void renderPaperTablesSection(const ReportContext&, SectionOutput&);  // paper_tables_section.cpp
void renderVerdictsGuideSection(const ReportContext&,
                                SectionOutput&);                      // verdicts_guide_section.cpp
void renderPairedSection(const ReportContext&, SectionOutput&);       // paired_section.cpp
void renderRanksSection(const ReportContext&, SectionOutput&);        // ranks_section.cpp
void renderProfilesSection(const ReportContext&, SectionOutput&);     // profiles_section.cpp
void renderPairedTestsSection(const ReportContext&, SectionOutput&);  // paired_tests_section.cpp
void renderTrialsSection(const ReportContext&, SectionOutput&);       // trials_section.cpp
void renderSweepSection(const ReportContext&, SectionOutput&);        // sweep_section.cpp
void renderDistanceSection(const ReportContext&, SectionOutput&);     // distance_table.cpp
void renderSection6Section(const ReportContext&, SectionOutput&);     // section6_report.cpp
void renderClaimsSection(const ReportContext&, SectionOutput&);       // claims_section.cpp
void renderFailuresSection(const ReportContext&, SectionOutput&);     // failures_section.cpp

const std::vector<ReportSection>& reportSections() {
  static const std::vector<ReportSection> sections = {
      {"run", "Run", &renderRunSection},
      {"solvers", "Solvers and what each minimizes", &renderSolversSection},
      {"scenarios", "Scenarios", &renderScenariosSection},
      {"paper-tables", "Tables 1–4 of the paper, mirrored", &renderPaperTablesSection},
      {"verdicts", "How to read the verdicts", &renderVerdictsGuideSection},
      {"paired", "Paired comparison over the corpus", &renderPairedSection},
      {"ranks", "Ranks across all solvers", &renderRanksSection},
      {"profiles", "Performance profiles", &renderProfilesSection},
      {"paired-tests", "Paired tests", &renderPairedTestsSection},
      {"trials", "Trials: success rates and distributions", &renderTrialsSection},
      {"sweep", "Weight sweep", &renderSweepSection},
      {"distance", "Distance to the frontier", &renderDistanceSection},
      {"section6", "Section 6: waypoints, obstacles, RRT* smoothing", &renderSection6Section},
      {"claims", "The paper's claims", &renderClaimsSection},
      {"failures", "Failure rows", &renderFailuresSection},
  };
  return sections;
}

}  // namespace smoothbench
