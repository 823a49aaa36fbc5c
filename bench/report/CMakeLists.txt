# report.md, the table CSVs and the SVG figures of a result set.
smoothbench_library(smoothbench_report bench/report
  SOURCES reporter.cpp svg_figure.cpp
  PUBLIC_DEPS smoothbench_tables
  PRIVATE_DEPS fmt::fmt)
