// Shards of a run: `run --shard K/N` takes the scenarios whose index in name order is K−1 mod N;
// a result set records its shard as the text "K/N" ("" for an unsharded run), which `merge` reads.
#pragma once

#include <string_view>

#include "solvers/expected.hpp"

namespace smoothbench {

/// Parses "K/N" (integers, 1 <= K <= N); the error names the value and the rule.
Status parseShard(std::string_view text, int& shard_index, int& shard_count);

}  // namespace smoothbench
