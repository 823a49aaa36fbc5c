#include "bench/report/report_compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <regex>
#include <sstream>
#include <string>
#include <system_error>

#include "bench/io/atomic_write.hpp"
#include "bench/io/csv.hpp"
#include "bench/results/result_schema.hpp"

namespace smoothbench {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxChangesPerFile = 20;
constexpr std::size_t kMaxShown = 100;

std::string shortened(const std::string& text) {
  return text.size() > kMaxShown ? text.substr(0, kMaxShown) + "..." : text;
}

ResultChange fileChange(const std::string& what, const std::string& old_value,
                        const std::string& new_value, const std::string& detail) {
  ResultChange change;
  change.what = what;
  change.old_value = shortened(old_value);
  change.new_value = shortened(new_value);
  change.detail = detail;
  change.regression = true;
  return change;
}

bool isTimingCsvColumn(const std::string& name) {
  if (name.rfind("time_ratio", 0) == 0) return true;  // the ratio and its interval's ends
  std::string_view base = name;
  // "composite_" is the prefix of reports written before the reference solver was a column.
  for (std::string_view prefix : {"reference_", "composite_", "baseline_"}) {
    if (base.substr(0, prefix.size()) == prefix) base.remove_prefix(prefix.size());
  }
  const ResultColumn* column = findResultColumn(base);
  return column && column->source == ColumnSource::kTiming;
}

bool isTimingTitle(std::string_view title) {
  if (title.find("time ratio") != std::string_view::npos ||
      title.find("time (µs") != std::string_view::npos) {
    return true;
  }
  // A column titled by a timing column of the results schema, by its title ("time median (µs)",
  // also as part of a longer title) or its name (planning_time_us).
  std::string_view name = title;
  while (!name.empty() && name.front() == ' ') name.remove_prefix(1);
  while (!name.empty() && name.back() == ' ') name.remove_suffix(1);
  for (const auto& column : resultColumns()) {
    if (column.source != ColumnSource::kTiming) continue;
    if (name == column.name || title.find(columnTitle(column)) != std::string_view::npos) {
      return true;
    }
  }
  return false;
}

// A sentence's measured planning time ("planning time 5.5e+04 µs") is timing: masked.
std::string withoutPlanningTime(std::string line) {
  static const std::regex kPlanningTime("planning time [-+0-9.e]+ µs");
  return std::regex_replace(line, kPlanningTime, "planning time (timing) µs");
}

// The cells of a markdown table line "| a | b \| c |" (pipes escaped as "\|" stay in a cell).
std::vector<std::string> markdownCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|' && line[i - 1] != '\\') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  if (!cell.empty()) cells.push_back(cell);
  return cells;
}

struct NumberedLine {
  std::size_t number;  // 1-based line number in the file
  std::string text;
};

// report.md without what depends on timing or on the run (see the header).
std::vector<NumberedLine> comparableReportLines(const std::string& text) {
  std::vector<NumberedLine> out;
  std::istringstream in(text);
  std::string line;
  std::size_t number = 0;
  bool in_run_section = false;
  bool in_timing_subsection = false;
  bool in_table = false;
  std::vector<bool> timing_cell;  // per cell of the current table
  while (std::getline(in, line)) {
    ++number;
    if (line.rfind("## ", 0) == 0) in_run_section = line.rfind("## Run", 0) == 0;
    // A subsection whose heading ends "(timing)" rests on solve times as a whole; it ends at the
    // next heading, or at the anchor a section starts with.
    if (line.rfind("<a id=", 0) == 0) in_timing_subsection = false;
    if (line.rfind("## ", 0) == 0 || line.rfind("### ", 0) == 0) {
      in_timing_subsection = line.rfind("### ", 0) == 0 && line.size() >= 8 &&
                             line.compare(line.size() - 8, 8, "(timing)") == 0;
    }
    if (in_run_section || in_timing_subsection) continue;
    if ((line.find(" faster than ") != std::string::npos ||
         line.find(" slower than ") != std::string::npos) &&
        line.size() >= 9 && line.compare(line.size() - 9, 9, "same run.") == 0) {
      continue;
    }
    if (line.empty() || line.find_first_not_of(' ') == std::string::npos) {
      in_table = false;
      continue;
    }
    if (line.front() != '|') {
      in_table = false;
      out.push_back({number, withoutPlanningTime(line)});
      continue;
    }
    const std::vector<std::string> cells = markdownCells(line);
    if (!in_table) {
      in_table = true;
      timing_cell.clear();
      for (const auto& cell : cells) timing_cell.push_back(isTimingTitle(cell));
    }
    std::vector<std::string> kept;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c < timing_cell.size() && timing_cell[c]) continue;
      kept.push_back(cells[c]);
    }
    out.push_back({number, fmt::format("|{}|", fmt::join(kept, "|"))});
  }
  return out;
}

void compareReportMd(const std::string& old_text, const std::string& new_text, double tolerance,
                     std::vector<ResultChange>& changes) {
  const auto a = comparableReportLines(old_text), b = comparableReportLines(new_text);
  std::size_t found = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()) && found < kMaxChangesPerFile; ++i) {
    if (sameTextWithinTolerance(a[i].text, b[i].text, tolerance,
                                NumberText::kFourSignificantDigits)) {
      continue;
    }
    ++found;
    changes.push_back(fileChange(fmt::format("report.md line {}", a[i].number), a[i].text,
                                 b[i].text, fmt::format("NEW line {}", b[i].number)));
  }
  if (a.size() != b.size()) {
    changes.push_back(fileChange("report.md", fmt::format("{} lines", a.size()),
                                 fmt::format("{} lines", b.size()),
                                 "different number of compared lines"));
  }
}

Status compareCsv(const std::string& name, const std::string& old_text, const std::string& new_text,
                  double tolerance, std::vector<ResultChange>& changes) {
  auto a = splitCsv(old_text, "OLD " + name);
  if (!a) return Error{a.error()};
  auto b = splitCsv(new_text, "NEW " + name);
  if (!b) return Error{b.error()};
  if (a->empty() || b->empty()) {
    if (a->empty() != b->empty()) changes.push_back(fileChange(name, "", "", "one file is empty"));
    return okStatus();
  }
  // Rows whose verdicts rest on timing (depends_on_timing = yes: claims on solve times, ranks
  // and profiles of the time) are left out of both files before they are compared row by row.
  const auto dropTimingRows = [](std::vector<std::vector<std::string>>& rows) {
    const auto& head = rows.front();
    const auto flag_at = std::find(head.begin(), head.end(), "depends_on_timing");
    if (flag_at == head.end()) return;
    const auto flag = static_cast<std::size_t>(flag_at - head.begin());
    rows.erase(std::remove_if(rows.begin() + 1, rows.end(),
                              [&](const std::vector<std::string>& row) {
                                return flag < row.size() && row[flag] == "yes";
                              }),
               rows.end());
  };
  dropTimingRows(*a);
  dropTimingRows(*b);
  const auto& header = a->front();
  if (header != b->front()) {
    changes.push_back(fileChange(name + " header", fmt::format("{}", fmt::join(header, ",")),
                                 fmt::format("{}", fmt::join(b->front(), ",")), "header differs"));
    return okStatus();
  }
  if (a->size() != b->size()) {
    changes.push_back(fileChange(name, fmt::format("{} rows", a->size() - 1),
                                 fmt::format("{} rows", b->size() - 1),
                                 "different number of rows"));
  }
  std::size_t found = 0;
  for (std::size_t r = 1; r < std::min(a->size(), b->size()); ++r) {
    const auto& old_row = (*a)[r];
    const auto& new_row = (*b)[r];
    for (std::size_t c = 0; c < header.size() && found < kMaxChangesPerFile; ++c) {
      if (isTimingCsvColumn(header[c])) continue;
      const std::string old_cell = c < old_row.size() ? old_row[c] : "";
      const std::string new_cell = c < new_row.size() ? new_row[c] : "";
      if (sameTextWithinTolerance(old_cell, new_cell, tolerance)) continue;
      ++found;
      changes.push_back(fileChange(fmt::format("{} row {} {}", name, r, header[c]), old_cell,
                                   new_cell, "differs"));
    }
  }
  return okStatus();
}

}  // namespace

Expected<std::vector<ResultChange>> compareReports(const fs::path& old_dir, const fs::path& new_dir,
                                                   double tolerance) {
  std::vector<ResultChange> changes;
  std::error_code error;
  if (!fs::is_regular_file(old_dir / "report.md", error)) {
    return Error{(old_dir / "report.md").string() + ": no report to compare (OLD)"};
  }
  std::vector<std::string> names = {"report.md"};
  std::vector<std::string> csv_names;
  for (const auto& entry : fs::directory_iterator(old_dir, error)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && entry.path().extension() == ".csv" && name != "results.csv") {
      csv_names.push_back(name);
    }
  }
  if (error) return Error{old_dir.string() + ": cannot list: " + error.message()};
  std::sort(csv_names.begin(), csv_names.end());
  names.insert(names.end(), csv_names.begin(), csv_names.end());
  for (const auto& name : names) {
    if (!fs::is_regular_file(new_dir / name, error)) {
      changes.push_back(fileChange(name, "present", "", "missing in NEW"));
      continue;
    }
    auto old_text = readWholeFile(old_dir / name);
    if (!old_text) return Error{old_text.error()};
    auto new_text = readWholeFile(new_dir / name);
    if (!new_text) return Error{new_text.error()};
    if (name == "report.md") {
      compareReportMd(*old_text, *new_text, tolerance, changes);
    } else if (auto status = compareCsv(name, *old_text, *new_text, tolerance, changes); !status) {
      return Error{status.error()};
    }
  }
  return changes;
}

}  // namespace smoothbench
