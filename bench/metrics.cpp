// PLACEHOLDER: being written this session.
#include "bench/metrics.hpp"

#include <stdexcept>

namespace smoothbench {
PathMetrics computeMetrics(const Path&, const Problem&) { throw std::logic_error("PLACEHOLDER"); }
}  // namespace smoothbench
