// The "How to read the verdicts" section: what feasible, each outcome, ranks, profiles and the
// paired tests mean, in a few lines (the definitions are in bench/results/feasibility.hpp and
// bench/verdicts/*.hpp).
#include <fmt/format.h>

#include "bench/report/report_sections.hpp"

namespace smoothbench {

void renderVerdictsGuideSection(const ReportContext& context, SectionOutput& out) {
  if (context.solvers.size() < 2) return;
  out.markdown += fmt::format(
      "- **Feasible** (results column `feasible`): status `ok` and, where the scenario has "
      "obstacles, a collision-free path (`collision_free` = 1). Every comparison below counts a "
      "row that is not feasible — a failure, a `constraint_violation`, an `inaccurate_metric`, "
      "an ok path through an obstacle — as a failure of its solver, never as an answer.\n"
      "- **Defined metrics**: a path with a kink (a tangent jump above 1e-6 rad: a polyline) "
      "has no finite κmax or ∫κ²ds; they are printed \"—\" (its discrete κmax beside them) and "
      "never compared.\n"
      "- **Outcomes** (paired.csv): `win` / `loss` / `tie` only when both rows are feasible and "
      "define the metric (the reference smaller / larger / equal within a relative 1e-6); "
      "`reference_failed`, `baseline_failed`, `both_failed` when a side is not feasible; "
      "`not_applicable` when a side is `unsupported`; `not_comparable` when a feasible side does "
      "not define the metric.\n"
      "- **Reference**: **{}** ({}; `run --reference` and `report --reference` choose it). Rows "
      "whose "
      "parameters derive from another row (a table's `from_row` parameters, a frontier series) "
      "are experiments about that row and are left out of every verdict below.\n"
      "- **Ranks**: per instance and metric, the feasible configurations ranked (1 = best, ties "
      "share the mean rank); the win matrix counts wins, losses and ties of every configuration "
      "against every other.\n"
      "- **Performance profiles** (Dolan & Moré 2002): for each configuration, the fraction of "
      "instances on which it is within a factor τ of the best configuration; failures never "
      "reach any τ.\n"
      "- **Paired tests**: over the instances where both are feasible, the median ratio "
      "baseline / reference with a distribution-free 95 % interval and the Wilcoxon "
      "signed-rank p-value: a ratio whose interval excludes 1 and a small p is a difference "
      "that is not noise.\n\n",
      context.reference, context.reference_reason);
}

}  // namespace smoothbench
