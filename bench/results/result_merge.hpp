// Joining the outputs of `smoothbench run --shard K/N` into one result set.
//
// The runner shards by scenario (all rows of a scenario are in one shard, in work-list order), and
// the unsharded work list is ordered by scenario name first. So the merge is: check the shards
// belong together, then stable-sort all rows by scenario name. The result equals an unsharded run
// of the same corpus, solvers and tables (timings aside).
#pragma once

#include <string>
#include <vector>

#include "bench/results/results.hpp"
#include "solvers/expected.hpp"

namespace smoothbench {

/// Errors: no shard; headers that disagree on corpus_version; shards of different N, a shard
/// given twice or missing (when the headers say "K/N"); a scenario present in two shards.
/// The merged header is the first shard's, with shard "" and the given command line.
Expected<ResultSet> mergeShards(const std::vector<ResultSet>& shards,
                                const std::string& command_line);

}  // namespace smoothbench
