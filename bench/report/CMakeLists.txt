# report.md, the table CSVs and the SVG figures of a result set; comparing two runs' reports.
smoothbench_library(smoothbench_report bench/report
  SOURCES claims_section.cpp distance_table.cpp report_compare.cpp report_options.cpp
          report_text.cpp reporter.cpp scenario_section.cpp section6_report.cpp svg_figure.cpp
  PUBLIC_DEPS smoothbench_tables smoothbench_claims
  PRIVATE_DEPS fmt::fmt)
