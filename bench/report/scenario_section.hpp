// The report's section for one scenario, whatever the corpus: every result row of the scenario
// with its numbers, and the figures of its measured paths.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "bench/io/output_directory.hpp"
#include "bench/report/svg_figure.hpp"
#include "bench/results/results.hpp"

namespace smoothbench {

/// Scenarios that get a section (and an index entry) of their own: the first ones in name order,
/// so that a corpus of thousands stays a readable report (its rows are all in results.csv).
inline constexpr std::size_t kMaxScenarioSections = 100;

/// The rows of one scenario, in results order, with the scenario's identity as recorded.
struct ScenarioRows {
  std::string name;
  int dim = 2;
  int degree = 0;
  std::string tags;
  std::vector<const ResultRow*> rows;
};

/// The scenarios of `rows` in name order (rows pointing into `rows`).
std::vector<ScenarioRows> scenariosOf(const std::vector<ResultRow>& rows);

/// HTML anchor id of a scenario's section ("scenario-" + fileStem(name)).
std::string scenarioAnchor(const std::string& name);

/// Appends to `md` the section: a heading with the anchor, the results table (solver, setting,
/// params, status, length, κmax, ∫κ² ds, curvature jumps, position and heading errors (the larger
/// of start and goal), median time; metric cells "—" for a row without metrics). With
/// `with_figures` and at least one measured path (a row with metrics: ok, inaccurate_metric,
/// constraint_violation), adds figures/scenario-<stem>-paths.svg (xy), for a 3D scenario also
/// -paths-xz.svg, and -curvature.svg to `files` and links them. A row whose message carries
/// kLeftFreeClause (a pose quantity the answer leaves free, e.g. the Dubins airplane's end pitch)
/// has its status marked "†" and its message quoted under the table.
/// `details` adds control polygons and curvature combs to the paths figures; `styles` gives every
/// configuration its style of the run (null: from this scenario's rows).
void writeScenarioSection(const ScenarioRows& scenario, bool with_figures,
                          std::vector<OutputFile>& files, std::string& md,
                          const FigureDetails& details = {}, const FigureStyles* styles = nullptr);

}  // namespace smoothbench
