// The report is a list of sections (report_sections.cpp), rendered in order into report.md; the
// index ("## Contents") is generated from the list. A section renders its body into a
// SectionOutput, or nothing when it has nothing to show (then it is left out, index included);
// renderReport writes its anchor and "## title" heading before the body.
//
// Adding a section: one file with its render function, plus one entry (declaration and list
// line) in report_sections.cpp.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "bench/io/output_directory.hpp"
#include "bench/report/report_context.hpp"

namespace smoothbench {

struct SectionOutput {
  std::string markdown;            // the body; empty: the section is left out
  std::vector<OutputFile> files;   // CSV files and figures, paths relative to the report
  std::vector<std::string> index;  // sub-entries of the index ("[name](#anchor): facts")
};

struct ReportSection {
  std::string_view anchor;  // the heading's id, e.g. "paired"
  std::string_view title;   // heading and index text
  void (*render)(const ReportContext& context, SectionOutput& out);
};

/// The sections in report order.
const std::vector<ReportSection>& reportSections();

}  // namespace smoothbench
