// Comparing the report files of two runs (`smoothbench compare --report OLD NEW`): report.md and
// every CSV file beside it (the table CSVs, paired.csv, failures.csv; not results.csv, which the
// result comparison covers), apart from what depends on timing or on the run itself:
//  - report.md: the "## Run" section (the run header), every "### " subsection whose heading
//    ends "(timing)", the speed-up lines ("... faster than ..., same run.") and table cells under
//    a timing title (one holding a timing column's title from the results schema, e.g. "time
//    median (µs)", or "time ratio") are left out, and blank lines ignored; the rest must be the
//    same text, numbers within the relative tolerance given their 4 printed significant digits
//    (NumberText);
//  - CSV files: rows whose depends_on_timing cell is "yes" (claims on solve times, ranks,
//    profiles and tests of the time) are left out of both files; then the same header (timing
//    columns left out: time_median_us, time_min_us, time_max_us, repetitions, with or without a
//    reference_/composite_/baseline_ prefix, and time_ratio) and the same rows, cells the same
//    text with numbers within the tolerance.
// A file of OLD that NEW lacks is a regression; every difference is a regression.
#pragma once

#include <filesystem>
#include <vector>

#include "bench/results/result_compare.hpp"
#include "solvers/expected.hpp"

namespace smoothbench {

/// The differences, as changes whose `what` names the file and the line, row or column. Errors:
/// OLD has no report.md, or a file cannot be read or parsed.
Expected<std::vector<ResultChange>> compareReports(const std::filesystem::path& old_dir,
                                                   const std::filesystem::path& new_dir,
                                                   double tolerance);

}  // namespace smoothbench
