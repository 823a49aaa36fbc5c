// How a result row's values and status appear in the report's tables (paper tables, sweeps):
// numbers of ok rows only, a metric the path does not define (bench/results/feasibility.hpp) as
// absent ("—"), and an ok row that is not feasible marked in its status.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "bench/results/results.hpp"

namespace smoothbench {

/// `column` of an ok row whose path defines it; empty otherwise (and for no row).
std::optional<double> shownValue(const ResultRow* row, std::string_view column);

/// "missing" for no row; the status, with ", not feasible: collides" for an ok row that is not
/// feasible; with `with_message`, ": <message>" after a status that is not ok.
std::string statusText(const ResultRow* row, bool with_message = false);

}  // namespace smoothbench
