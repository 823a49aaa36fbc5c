# report.md, the table CSVs and the SVG figures of a result set; comparing two runs' reports.
smoothbench_library(smoothbench_report bench/report
  SOURCES claims_section.cpp distance_table.cpp failures_section.cpp paired_section.cpp
          paired_tests_section.cpp paper_tables_section.cpp profiles_section.cpp
          ranks_section.cpp report_compare.cpp report_context.cpp report_options.cpp
          report_sections.cpp report_text.cpp reporter.cpp row_cells.cpp run_section.cpp
          scenario_section.cpp section6_report.cpp svg_figure.cpp sweep_section.cpp
          trials_section.cpp verdicts_guide_section.cpp
  PUBLIC_DEPS smoothbench_verdicts
  PRIVATE_DEPS fmt::fmt)
