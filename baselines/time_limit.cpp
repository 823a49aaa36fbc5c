#include "baselines/time_limit.hpp"

#include <string>

namespace smoothbench {

ParamSpec maxTimeParam(std::string_view scope) {
  return ParamSpec::real("max_time_s", kDefaultMaxTimeSeconds, kMaxTimeRange,
                         "time limit in seconds, wall clock, " + std::string(scope));
}

}  // namespace smoothbench
